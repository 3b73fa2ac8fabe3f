#include "mcid/bullet_sim/unexpected_contacts.hpp"

#include <algorithm>

namespace mcid {

UnexpectedContactMonitor::UnexpectedContactMonitor(const Model& model,
                                                   const WorldGeometry& world,
                                                   double episode_gap)
    : world_(world),
      episode_gap_(episode_gap),
      links_(static_cast<std::size_t>(model.bodyCount())) {
  for (BodyIndex b = 0; b < model.bodyCount(); ++b)
    links_[static_cast<std::size_t>(b)].record.link = model.body(b).name;
  order_.reserve(links_.size());
}

void UnexpectedContactMonitor::update(const PlantState& state, double dt) {
  links_in_contact_ = 0;
  force_ = 0.0;
  strongest_link_ = -1.0;
  double strongest = 0.0;
  for (std::size_t b = 0; b < links_.size(); ++b) {
    const double f = state.unexpected_magnitude[static_cast<Eigen::Index>(b)];
    if (!(f > 0.0)) continue;
    LinkState& l = links_[b];
    UnexpectedContactRecord& r = l.record;
    if (!l.touched) {
      l.touched = true;
      r.first_time = state.time;
      order_.push_back(static_cast<int>(b));
      if (first_time_ < 0.0) first_time_ = state.time;
    }
    if (state.time - l.last_contact > episode_gap_ + 1e-9) ++r.episodes;
    l.last_contact = r.last_time = state.time;
    r.impulse += f * dt;
    r.max_force = std::max(r.max_force, f);
    const int box = state.unexpected_box[b];
    if (box >= 0 && std::find(l.boxes.begin(), l.boxes.end(), box) == l.boxes.end()) {
      l.boxes.push_back(box);
      r.obstacles.push_back(world_.boxes[static_cast<std::size_t>(box)].name);
    }
    ++links_in_contact_;
    force_ += f;
    if (f > strongest) {
      strongest = f;
      strongest_link_ = static_cast<double>(b);
      strongest_point_ = state.unexpected_point[b];
    }
  }
}

int UnexpectedContactMonitor::episodes() const {
  int n = 0;
  for (const LinkState& l : links_) n += l.record.episodes;
  return n;
}

double UnexpectedContactMonitor::impulse() const {
  double s = 0.0;
  for (const LinkState& l : links_) s += l.record.impulse;
  return s;
}

double UnexpectedContactMonitor::maxForce() const {
  double m = 0.0;
  for (const LinkState& l : links_) m = std::max(m, l.record.max_force);
  return m;
}

std::vector<UnexpectedContactRecord> UnexpectedContactMonitor::records() const {
  std::vector<UnexpectedContactRecord> out;
  for (int b : order_) out.push_back(links_[static_cast<std::size_t>(b)].record);
  return out;
}

}  // namespace mcid
