#include "mcid/config/outcome_table_loader.hpp"

#include <cctype>
#include <filesystem>

#include "yaml_node.hpp"

#include "mcid/config/paths.hpp"

namespace mcid::config {

OutcomeTable loadOutcomeTable(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.allowOnly({"sets", "rows", "cfr_figures"});
  OutcomeTable t;
  t.file = std::filesystem::absolute(path).lexically_normal().string();
  // `--set` assignments on every row, ahead of the row's own.
  auto readSets = [](const YamlNode& sets, std::vector<std::string>& into) {
    if (!sets.isSequence()) sets.fail("expected a list of key.path=value");
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const std::string s = sets.at(k).asString();
      if (s.find('=') == std::string::npos) sets.at(k).fail("expected key.path=value");
      into.push_back(s);
    }
  };
  if (root.has("sets")) readSets(root["sets"], t.sets);
  const YamlNode rows = root["rows"];
  if (!rows.isSequence() || rows.size() == 0) rows.fail("expected a list of rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const YamlNode n = rows.at(i);
    n.allowOnly({"id", "section", "description", "scenario", "pending", "sets", "seed", "paper",
                 "quick", "figures"});
    OutcomeRow r;
    r.id = n["id"].asString();
    for (const char c : r.id)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
        n["id"].fail("expected letters, digits, '_' or '-' (it names a directory)");
    for (const auto& other : t.rows)
      if (other.id == r.id) n["id"].fail("duplicate row id '" + r.id + "'");
    r.section = n["section"].asString();
    r.description = n["description"].asString();
    r.scenario = resolveRelativeTo(n["scenario"].asString(), path);
    r.pending = n.getString("pending", "");
    r.sets = t.sets;
    if (n.has("sets")) readSets(n["sets"], r.sets);
    const int seed = n.getInt("seed", 1);
    if (seed < 0) n["seed"].fail("expected an integer >= 0");
    r.seed = static_cast<std::uint64_t>(seed);
    const YamlNode paper = n["paper"];
    paper.allowOnly({"success", "outcome"});
    r.paper_success = paper["success"].asBool();
    r.paper_outcome = paper["outcome"].asString();
    r.quick = n.getBool("quick", false);
    if (n.has("figures")) {
      const YamlNode figures = n["figures"];
      if (!figures.isMap()) figures.fail("expected a map figure number -> PNG of the run");
      for (const auto& key : figures.keys()) {
        int number = 0;
        try {
          number = std::stoi(key);
        } catch (const std::exception&) {
          figures[key].fail("expected a figure number");
        }
        r.figures.emplace_back(number, figures[key].asString());
      }
    }
    t.rows.push_back(std::move(r));
  }
  if (root.has("cfr_figures")) {
    const YamlNode figures = root["cfr_figures"];
    for (std::size_t i = 0; i < figures.size(); ++i) {
      const YamlNode f = figures.at(i);
      f.allowOnly({"figure", "plan", "quick"});
      CfrFigure c;
      c.figure = f["figure"].asInt();
      c.plan = resolveRelativeTo(f["plan"].asString(), path);
      if (!std::filesystem::exists(c.plan)) f["plan"].fail("plan file not found: " + c.plan);
      c.quick = f.getBool("quick", true);
      t.cfr_figures.push_back(c);
    }
  }
  return t;
}

std::string defaultOutcomeTablePath() {
  return (std::filesystem::path(dataRoot()) / "config" / "reproduce" / "outcome_table.yaml")
      .string();
}

}  // namespace mcid::config
