// Mesh and point-file readers, mesh path resolution. The only file that includes TinyXML.
#include "mcid/model/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <tinyxml.h>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

namespace fs = std::filesystem;

std::string readBytes(const std::string& path) {
  std::error_code ec;
  MCID_THROW_UNLESS(!fs::is_directory(path, ec), ModelError, path,
                    ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot read the file (" + std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  MCID_THROW_UNLESS(!in.bad(), ModelError, path, ": cannot read the file");
  return text.str();
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void requireFinite(const Eigen::Vector3d& v, const std::string& path, const char* what) {
  MCID_THROW_UNLESS(v.allFinite(), ModelError, path, ": ", what, " has a non-finite coordinate");
}

void checkTriangles(const TriangleMesh& mesh, const std::string& path) {
  MCID_THROW_UNLESS(!mesh.vertices.empty(), ModelError, path, ": no vertices");
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int i : t)
      MCID_THROW_UNLESS(i >= 0 && i < n, ModelError, path, ": vertex index ", i, " out of range (",
                        n, " vertices)");
}

// ---------------------------------------------------------------- STL
TriangleMesh readStl(const std::string& bytes, const std::string& path) {
  TriangleMesh mesh;
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(count)) {  // binary
      for (std::uint32_t t = 0; t < count; ++t) {
        const char* record = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
        std::array<int, 3> tri{};
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, record + 12 + 12 * k, 12);
          const Eigen::Vector3d v(xyz[0], xyz[1], xyz[2]);
          requireFinite(v, path, "a vertex");
          tri[static_cast<std::size_t>(k)] = static_cast<int>(mesh.vertices.size());
          mesh.vertices.push_back(v);
        }
        mesh.triangles.push_back(tri);
      }
      checkTriangles(mesh, path);
      return mesh;
    }
  }
  std::istringstream in(bytes);
  std::string word;
  MCID_THROW_UNLESS(in >> word && word == "solid", ModelError, path,
                    ": not an STL file (binary size does not match its triangle count, and it "
                    "does not start with 'solid')");
  std::vector<int> facet;
  while (in >> word) {
    if (word == "vertex") {
      Eigen::Vector3d v;
      MCID_THROW_UNLESS(in >> v.x() >> v.y() >> v.z(), ModelError, path,
                        ": ASCII STL: 'vertex' needs three numbers");
      requireFinite(v, path, "a vertex");
      facet.push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.push_back(v);
    } else if (word == "endfacet") {
      MCID_THROW_UNLESS(facet.size() >= 3, ModelError, path,
                        ": ASCII STL: a facet with fewer than 3 vertices");
      for (std::size_t k = 1; k + 1 < facet.size(); ++k)
        mesh.triangles.push_back({facet[0], facet[k], facet[k + 1]});
      facet.clear();
    }
  }
  checkTriangles(mesh, path);
  return mesh;
}

// ---------------------------------------------------------------- OBJ
TriangleMesh readObj(const std::string& bytes, const std::string& path) {
  TriangleMesh mesh;
  std::istringstream in(bytes);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream ls(line);
    std::string tag;
    if (!(ls >> tag)) continue;
    if (tag == "v") {
      Eigen::Vector3d v;
      MCID_THROW_UNLESS(ls >> v.x() >> v.y() >> v.z(), ModelError, path, ": line ", line_number,
                        ": 'v' needs three numbers");
      requireFinite(v, path, "a vertex");
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string corner;
      while (ls >> corner) {
        // "i", "i/t", "i//n" or "i/t/n": 1-based, negative counts back from the last vertex.
        long index = 0;
        try {
          index = std::stol(corner.substr(0, corner.find('/')));
        } catch (const std::exception&) {
          throw ModelError(path + ": line " + std::to_string(line_number) + ": bad face corner '" +
                           corner + "'");
        }
        const long n = static_cast<long>(mesh.vertices.size());
        const long zero_based = index > 0 ? index - 1 : n + index;
        MCID_THROW_UNLESS(index != 0 && zero_based >= 0 && zero_based < n, ModelError, path,
                          ": line ", line_number, ": vertex index ", index, " out of range (", n,
                          " vertices so far)");
        face.push_back(static_cast<int>(zero_based));
      }
      MCID_THROW_UNLESS(face.size() >= 3, ModelError, path, ": line ", line_number,
                        ": a face needs at least 3 vertices");
      for (std::size_t k = 1; k + 1 < face.size(); ++k)
        mesh.triangles.push_back({face[0], face[k], face[k + 1]});
    }
  }
  checkTriangles(mesh, path);
  return mesh;
}

// ---------------------------------------------------------------- COLLADA
std::vector<double> numbers(const TiXmlElement* e, const std::string& path, const char* what) {
  std::vector<double> out;
  const char* text = e ? e->GetText() : nullptr;
  if (text == nullptr) return out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    MCID_THROW_UNLESS(end != token.c_str() && *end == '\0' && std::isfinite(x), ModelError, path,
                      ": COLLADA: <", what, ">: '", token, "' is not a finite number");
    out.push_back(x);
  }
  return out;
}

/// An attribute's text, "" when absent.
std::string attribute(const TiXmlElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value != nullptr ? value : "";
}

std::string idOfUrl(const char* url) {
  if (url == nullptr) return {};
  return url[0] == '#' ? std::string(url + 1) : std::string(url);
}

/// One <geometry>: its vertex positions and triangles (indices into the positions).
using Geometry = TriangleMesh;

Geometry readColladaGeometry(const TiXmlElement* geometry, const std::string& path) {
  Geometry g;
  const TiXmlElement* mesh = geometry->FirstChildElement("mesh");
  if (mesh == nullptr) return g;  // splines and convex_mesh: not triangles, ignored
  const std::string where = "geometry '" + attribute(geometry, "id") + "'";
  std::map<std::string, std::pair<std::vector<double>, int>> sources;  // id -> floats, stride
  for (const TiXmlElement* s = mesh->FirstChildElement("source"); s;
       s = s->NextSiblingElement("source")) {
    const TiXmlElement* accessor = nullptr;
    if (const TiXmlElement* tc = s->FirstChildElement("technique_common"))
      accessor = tc->FirstChildElement("accessor");
    int stride = 3;
    if (accessor != nullptr && accessor->Attribute("stride") != nullptr)
      stride = std::atoi(accessor->Attribute("stride"));
    sources[attribute(s, "id")] = {
        numbers(s->FirstChildElement("float_array"), path, "float_array"), stride};
  }
  std::string position_source;
  const TiXmlElement* vertices = mesh->FirstChildElement("vertices");
  MCID_THROW_UNLESS(vertices != nullptr, ModelError, path, ": COLLADA: ", where, ": no <vertices>");
  const std::string vertices_id = attribute(vertices, "id");
  for (const TiXmlElement* in = vertices->FirstChildElement("input"); in;
       in = in->NextSiblingElement("input"))
    if (attribute(in, "semantic") == "POSITION") position_source = idOfUrl(in->Attribute("source"));
  const auto found = sources.find(position_source);
  MCID_THROW_UNLESS(found != sources.end(), ModelError, path, ": COLLADA: ", where,
                    ": the POSITION source '", position_source, "' is missing");
  const auto& [floats, stride] = found->second;
  MCID_THROW_UNLESS(stride >= 3, ModelError, path, ": COLLADA: ", where,
                    ": the POSITION source needs a stride >= 3, got ", stride);
  for (std::size_t k = 0; k + 2 < floats.size(); k += static_cast<std::size_t>(stride))
    g.vertices.emplace_back(floats[k], floats[k + 1], floats[k + 2]);
  const int n = static_cast<int>(g.vertices.size());

  for (const char* kind : {"triangles", "polylist", "polygons"}) {
    for (const TiXmlElement* prim = mesh->FirstChildElement(kind); prim;
         prim = prim->NextSiblingElement(kind)) {
      int offset = -1, inputs = 0;
      for (const TiXmlElement* in = prim->FirstChildElement("input"); in;
           in = in->NextSiblingElement("input")) {
        const int o = in->Attribute("offset") ? std::atoi(in->Attribute("offset")) : 0;
        inputs = std::max(inputs, o + 1);
        if (attribute(in, "semantic") == "VERTEX") {
          MCID_THROW_UNLESS(idOfUrl(in->Attribute("source")) == vertices_id, ModelError, path,
                            ": COLLADA: ", where, ": <", kind, "> names unknown vertices");
          offset = o;
        }
      }
      MCID_THROW_UNLESS(offset >= 0, ModelError, path, ": COLLADA: ", where, ": <", kind,
                        "> has no VERTEX input");
      auto corner = [&](const std::vector<double>& p, std::size_t c) {
        const std::size_t at = c * static_cast<std::size_t>(inputs) + offset;
        MCID_THROW_UNLESS(at < p.size(), ModelError, path, ": COLLADA: ", where, ": <", kind,
                          "> <p> is too short");
        const double i = p[at];
        MCID_THROW_UNLESS(i >= 0 && i < n && i == std::floor(i), ModelError, path,
                          ": COLLADA: ", where, ": vertex index ", i, " out of range (", n,
                          " vertices)");
        return static_cast<int>(i);
      };
      auto fan = [&](const std::vector<double>& p, std::size_t first, std::size_t count) {
        for (std::size_t k = 1; k + 1 < count; ++k)
          g.triangles.push_back({corner(p, first), corner(p, first + k), corner(p, first + k + 1)});
      };
      if (std::string(kind) == "polygons") {
        for (const TiXmlElement* pe = prim->FirstChildElement("p"); pe;
             pe = pe->NextSiblingElement("p")) {
          const std::vector<double> p = numbers(pe, path, "p");
          fan(p, 0, p.size() / static_cast<std::size_t>(inputs));
        }
        continue;
      }
      const std::vector<double> p = numbers(prim->FirstChildElement("p"), path, "p");
      if (std::string(kind) == "triangles") {
        const std::size_t corners = p.size() / static_cast<std::size_t>(inputs);
        for (std::size_t c = 0; c + 2 < corners; c += 3) fan(p, c, 3);
      } else {
        std::size_t first = 0;
        for (double count : numbers(prim->FirstChildElement("vcount"), path, "vcount")) {
          fan(p, first, static_cast<std::size_t>(count));
          first += static_cast<std::size_t>(count);
        }
      }
    }
  }
  return g;
}

Eigen::Matrix4d nodeTransform(const TiXmlElement* node, const std::string& path) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  for (const TiXmlElement* e = node->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (tag == "matrix") {
      const std::vector<double> m = numbers(e, path, "matrix");
      MCID_THROW_UNLESS(m.size() == 16, ModelError, path, ": COLLADA: <matrix> needs 16 numbers");
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) T(r, c) = m[static_cast<std::size_t>(4 * r + c)];
    } else if (tag == "translate" || tag == "scale") {
      const std::vector<double> v = numbers(e, path, tag.c_str());
      MCID_THROW_UNLESS(v.size() == 3, ModelError, path, ": COLLADA: <", tag, "> needs 3 numbers");
      if (tag == "translate")
        T.topRightCorner<3, 1>() << v[0], v[1], v[2];
      else
        T.diagonal().head<3>() << v[0], v[1], v[2];
    } else if (tag == "rotate") {
      const std::vector<double> v = numbers(e, path, "rotate");
      MCID_THROW_UNLESS(v.size() == 4, ModelError, path, ": COLLADA: <rotate> needs 4 numbers");
      const Eigen::Vector3d axis(v[0], v[1], v[2]);
      if (axis.norm() > 0)
        T.topLeftCorner<3, 3>() =
            Eigen::AngleAxisd(v[3] * M_PI / 180.0, axis.normalized()).toRotationMatrix();
    } else {
      continue;
    }
    X = X * T;
  }
  return X;
}

void appendTransformed(const Geometry& g, const Eigen::Matrix4d& X, TriangleMesh& out) {
  const int first = static_cast<int>(out.vertices.size());
  for (const Eigen::Vector3d& v : g.vertices)
    out.vertices.push_back((X * v.homogeneous()).head<3>());
  for (const auto& t : g.triangles)
    out.triangles.push_back({first + t[0], first + t[1], first + t[2]});
}

void visitNode(const TiXmlElement* node,
               const Eigen::Matrix4d& X_parent,
               const std::map<std::string, Geometry>& geometries,
               const std::string& path,
               TriangleMesh& out) {
  const Eigen::Matrix4d X = X_parent * nodeTransform(node, path);
  for (const TiXmlElement* ig = node->FirstChildElement("instance_geometry"); ig;
       ig = ig->NextSiblingElement("instance_geometry")) {
    const auto g = geometries.find(idOfUrl(ig->Attribute("url")));
    MCID_THROW_UNLESS(g != geometries.end(), ModelError, path,
                      ": COLLADA: a node instantiates the unknown geometry '", attribute(ig, "url"),
                      "'");
    appendTransformed(g->second, X, out);
  }
  for (const TiXmlElement* child = node->FirstChildElement("node"); child;
       child = child->NextSiblingElement("node"))
    visitNode(child, X, geometries, path, out);
}

TriangleMesh readCollada(const std::string& bytes, const std::string& path) {
  TiXmlDocument doc;
  doc.Parse(bytes.c_str());
  MCID_THROW_UNLESS(!doc.Error(), ModelError, path, ": not valid XML (", doc.ErrorDesc(),
                    " at line ", doc.ErrorRow(), ")");
  const TiXmlElement* root = doc.RootElement();
  MCID_THROW_UNLESS(root != nullptr && std::string(root->Value()) == "COLLADA", ModelError, path,
                    ": not a COLLADA file (no <COLLADA> root element)");
  Eigen::Matrix4d X_file = Eigen::Matrix4d::Identity();  // unit and up axis
  if (const TiXmlElement* asset = root->FirstChildElement("asset")) {
    if (const TiXmlElement* unit = asset->FirstChildElement("unit");
        unit && unit->Attribute("meter"))
      X_file.topLeftCorner<3, 3>() *= std::atof(unit->Attribute("meter"));
    if (const TiXmlElement* up = asset->FirstChildElement("up_axis"); up && up->GetText()) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      const std::string axis = up->GetText();
      if (axis == "Y_UP") R << 1, 0, 0, 0, 0, -1, 0, 1, 0;   // y -> z
      if (axis == "X_UP") R << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // x -> z
      X_file.topLeftCorner<3, 3>() = R * X_file.topLeftCorner<3, 3>();
    }
  }
  std::map<std::string, Geometry> geometries;
  for (const TiXmlElement* lib = root->FirstChildElement("library_geometries"); lib;
       lib = lib->NextSiblingElement("library_geometries"))
    for (const TiXmlElement* g = lib->FirstChildElement("geometry"); g;
         g = g->NextSiblingElement("geometry"))
      geometries[attribute(g, "id")] = readColladaGeometry(g, path);

  const TiXmlElement* scene_ref = nullptr;
  if (const TiXmlElement* scene = root->FirstChildElement("scene"))
    scene_ref = scene->FirstChildElement("instance_visual_scene");
  const TiXmlElement* scene = nullptr;
  for (const TiXmlElement* lib = root->FirstChildElement("library_visual_scenes");
       lib && scene == nullptr; lib = lib->NextSiblingElement("library_visual_scenes"))
    for (const TiXmlElement* s = lib->FirstChildElement("visual_scene"); s;
         s = s->NextSiblingElement("visual_scene"))
      if (scene_ref == nullptr || idOfUrl(scene_ref->Attribute("url")) == attribute(s, "id")) {
        scene = s;
        break;
      }
  TriangleMesh mesh;
  if (scene != nullptr) {
    for (const TiXmlElement* node = scene->FirstChildElement("node"); node;
         node = node->NextSiblingElement("node"))
      visitNode(node, X_file, geometries, path, mesh);
  } else {
    for (const auto& [id, g] : geometries) appendTransformed(g, X_file, mesh);
  }
  MCID_THROW_UNLESS(!mesh.vertices.empty(), ModelError, path,
                    ": COLLADA: no triangles in the file's scene");
  checkTriangles(mesh, path);
  return mesh;
}

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

TriangleMesh readMesh(const std::string& path) {
  const std::string ext = lowerExtension(path);
  MCID_THROW_UNLESS(ext == ".stl" || ext == ".obj" || ext == ".dae", ModelError, path,
                    ": unsupported mesh format '", ext, "' (expected .stl, .obj or .dae)");
  const std::string bytes = readBytes(path);
  if (ext == ".stl") return readStl(bytes, path);
  if (ext == ".obj") return readObj(bytes, path);
  return readCollada(bytes, path);
}

std::vector<Eigen::Vector3d> readPointsFile(const std::string& path) {
  std::istringstream in(readBytes(path));
  int dimension = 0;
  long count = 0;
  std::string rest;
  MCID_THROW_UNLESS(in >> dimension && dimension == 3, ModelError, path,
                    ": a point file starts with its dimension 3");
  MCID_THROW_UNLESS(in >> count && count > 0, ModelError, path,
                    ": the second line must start with the point count (> 0)");
  std::getline(in, rest);  // the facet and ridge counts of qhull's output
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(count));
  for (long i = 0; i < count; ++i) {
    Eigen::Vector3d p;
    MCID_THROW_UNLESS(in >> p.x() >> p.y() >> p.z(), ModelError, path, ": point ", i + 1, " of ",
                      count, ": expected three numbers");
    requireFinite(p, path, "a point");
    points.push_back(p);
  }
  return points;
}

std::string resolveMeshPath(const std::string& uri,
                            const std::string& urdf_path,
                            const MeshSources& sources) {
  const fs::path urdf_dir = fs::absolute(fs::path(urdf_path)).parent_path();
  auto require = [&](const fs::path& p) {
    MCID_THROW_UNLESS(isFile(p), ModelError, "mesh '", uri, "': file not found: ", p.string());
    return p.lexically_normal().string();
  };
  for (const char* scheme : {"package://", "model://"}) {
    const std::string prefix = scheme;
    if (uri.rfind(prefix, 0) != 0) continue;
    const std::string rest = uri.substr(prefix.size());
    const auto slash = rest.find('/');
    MCID_THROW_UNLESS(slash != std::string::npos && slash > 0, ModelError, "mesh '", uri,
                      "': expected ", prefix, "<package>/<path>");
    const std::string package = rest.substr(0, slash), relative = rest.substr(slash + 1);
    for (const auto& [name, folder] : sources.packages)
      if (name == package) return require(fs::path(folder) / relative);
    std::string looked;
    fs::path dir = urdf_dir;
    for (int up = 0; up < 4; ++up) {
      if (isFile(dir / relative)) return (dir / relative).lexically_normal().string();
      looked += (looked.empty() ? "" : ", ") + dir.string();
      if (!dir.has_parent_path() || dir.parent_path() == dir) break;
      dir = dir.parent_path();
    }
    throw ModelError("mesh '" + uri + "': no " + relative + " under " + looked +
                     " (set meshes.packages." + package + " in the robot configuration)");
  }
  if (uri.rfind("file://", 0) == 0) return require(fs::path(uri.substr(7)));
  const fs::path p(uri);
  return require(p.is_absolute() ? p : urdf_dir / p);
}

std::vector<Eigen::Vector3d> meshCollisionPoints(const CollisionShape& shape,
                                                 const std::string& urdf_path,
                                                 const MeshSources& sources) {
  MCID_THROW_UNLESS(shape.kind == CollisionShape::Kind::kMesh, ModelError, "link '", shape.link,
                    "': not a mesh collision shape");
  std::vector<Eigen::Vector3d> points;
  const std::string context = "link '" + shape.link + "': collision ";
  try {
    if (!sources.collision_hulls.empty()) {
      // The hull file stands for the mesh: named by the mesh's stem, in the mesh's frame.
      std::string file = sources.collision_hulls;
      const std::string stem = fs::path(shape.mesh_file).stem().string();
      for (auto at = file.find("{stem}"); at != std::string::npos; at = file.find("{stem}"))
        file.replace(at, 6, stem);
      points = readPointsFile(file);
    } else {
      points = readMesh(resolveMeshPath(shape.mesh_file, urdf_path, sources)).vertices;
    }
  } catch (const ModelError& e) {
    const std::string what = e.what();
    // resolveMeshPath names the mesh already; the readers name the file.
    throw ModelError(context + (what.rfind("mesh '", 0) == 0
                                    ? what
                                    : "mesh '" + shape.mesh_file + "': " + what));
  }
  for (Eigen::Vector3d& p : points) p = p.cwiseProduct(shape.mesh_scale);
  return points;
}

}  // namespace mcid
