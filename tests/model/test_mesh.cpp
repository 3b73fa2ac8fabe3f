// Mesh readers (STL binary and ASCII, OBJ, COLLADA), hull point files, mesh path resolution and
// the collision points of a URDF mesh shape. Expected values are written by hand into the files
// the tests create; the COLLADA reader is held against JVRC-1's ready convex hulls (qhull's output
// shipped with the robot, an independent reading of the same meshes).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"
#include "model_test_utils.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/mesh.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

/// writeTempFile for a path with folders.
std::string writeNested(const std::string& relative, const std::string& content) {
  const fs::path path = fs::path(writeTempFile("nested_root", "")).parent_path() / relative;
  fs::create_directories(path.parent_path());
  std::ofstream(path) << content;
  return path.string();
}

Eigen::Vector3d lowest(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d lo = v.front();
  for (const auto& p : v) lo = lo.cwiseMin(p);
  return lo;
}
Eigen::Vector3d highest(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d hi = v.front();
  for (const auto& p : v) hi = hi.cwiseMax(p);
  return hi;
}

/// The 12 triangles of the cube [0, 1]³.
std::vector<std::array<Eigen::Vector3d, 3>> cubeTriangles() {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i) c.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<std::array<Eigen::Vector3d, 3>> t;
  for (const auto& f : faces) {
    t.push_back({c[f[0]], c[f[1]], c[f[2]]});
    t.push_back({c[f[0]], c[f[2]], c[f[3]]});
  }
  return t;
}

TEST(MeshReaders, BinaryStl) {
  std::string bytes(80, ' ');
  const auto tris = cubeTriangles();
  const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float record[12] = {0};
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) record[3 + 3 * k + i] = static_cast<float>(t[k][i]);
    bytes.append(reinterpret_cast<const char*>(record), 48);
    bytes.append(2, '\0');
  }
  const TriangleMesh m = readMesh(writeTempFile("cube.STL", bytes));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 36u);
  EXPECT_EQ(lowest(m.vertices), Eigen::Vector3d::Zero());
  EXPECT_EQ(highest(m.vertices), Eigen::Vector3d::Ones());
}

TEST(MeshReaders, AsciiStl) {
  std::string text = "solid cube\n";
  for (const auto& t : cubeTriangles()) {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (const auto& v : t)
      text += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
              std::to_string(v.z()) + "\n";
    text += "  endloop\n endfacet\n";
  }
  text += "endsolid cube\n";
  const TriangleMesh m = readMesh(writeTempFile("cube_ascii.stl", text));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(highest(m.vertices), Eigen::Vector3d::Ones());
}

TEST(MeshReaders, ObjWithQuadsAndNegativeIndices) {
  const std::string text =
      "# a unit square and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\nv 0 0 2\nf -1 1 2\n";
  const TriangleMesh m = readMesh(writeTempFile("square.obj", text));
  ASSERT_EQ(m.triangles.size(), 3u);  // the quad fanned into two
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{4, 0, 1}));
  EXPECT_EQ(highest(m.vertices), Eigen::Vector3d(1, 1, 2));
}

/// A COLLADA file with one triangle (0,0,0), (100,0,0), (0,100,0) in centimetres (unit 0.01),
/// Y up, instantiated by a node that translates it by (0, 0, 50) and one nested node that also
/// scales it by 2.
std::string colladaTriangle(const std::string& extra_primitive = "") {
  return R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri"><mesh>
      <source id="tri-pos"><float_array id="a" count="9">0 0 0 100 0 0 0 100 0</float_array>
        <technique_common><accessor source="#a" count="3" stride="3"/></technique_common></source>
      <source id="tri-nrm"><float_array id="b" count="3">0 0 1</float_array></source>
      <vertices id="tri-v"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-v" offset="0"/>
        <input semantic="NORMAL" source="#tri-nrm" offset="1"/><p>0 0 1 0 2 0</p></triangles>
      )" +
         extra_primitive + R"(
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="n"><translate>0 0 50</translate><instance_geometry url="#tri"/>
      <node id="m"><scale>2 2 2</scale><instance_geometry url="#tri"/></node>
    </node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";
}

TEST(MeshReaders, ColladaAppliesNodesUnitAndUpAxis) {
  const TriangleMesh m = readMesh(writeTempFile("tri.dae", colladaTriangle()));
  ASSERT_EQ(m.vertices.size(), 6u);
  ASSERT_EQ(m.triangles.size(), 2u);
  // Y up → Z up: (x, y, z) → (x, −z, y); centimetres → metres; then the node transforms, which
  // act in the file's own (Y-up, cm) frame.
  EXPECT_TRUE(m.vertices[1].isApprox(Eigen::Vector3d(1.0, -0.5, 0.0), 1e-12)) << m.vertices[1];
  EXPECT_TRUE(m.vertices[2].isApprox(Eigen::Vector3d(0.0, -0.5, 1.0), 1e-12)) << m.vertices[2];
  EXPECT_TRUE(m.vertices[4].isApprox(Eigen::Vector3d(2.0, -0.5, 0.0), 1e-12)) << m.vertices[4];
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{3, 4, 5}));
}

TEST(MeshReaders, ColladaPolylistIsFanned) {
  const std::string quad =
      R"(<polylist count="1"><input semantic="VERTEX" source="#tri-v" offset="0"/>
        <vcount>3</vcount><p>2 1 0</p></polylist>)";
  const TriangleMesh m = readMesh(writeTempFile("poly.dae", colladaTriangle(quad)));
  EXPECT_EQ(m.triangles.size(), 4u);  // (triangle + polylist) × two instances
}

TEST(MeshReaders, BadFilesNameTheFileAndTheFault) {
  const std::string missing =
      (fs::path(writeTempFile("x", "")).parent_path() / "nope.dae").string();
  EXPECT_NE(errorOf([&] { readMesh(missing); }).find(missing + ": cannot read the file"),
            std::string::npos);
  const std::string ply = writeTempFile("mesh.ply", "ply\n");
  EXPECT_NE(errorOf([&] { readMesh(ply); }).find("unsupported mesh format '.ply'"),
            std::string::npos);
  const std::string broken = writeTempFile("broken.dae", "<COLLADA><asset>");
  EXPECT_NE(errorOf([&] { readMesh(broken); }).find(broken + ": not valid XML"), std::string::npos);
  std::string bad_index = colladaTriangle();
  bad_index.replace(bad_index.find("<p>0 0 1 0 2 0</p>"), 18, "<p>0 0 1 0 7 0</p>");
  const std::string bad = writeTempFile("bad_index.dae", bad_index);
  EXPECT_NE(errorOf([&] { readMesh(bad); }).find("vertex index 7 out of range (3 vertices)"),
            std::string::npos);
  const std::string stl = writeTempFile("junk.stl", std::string(100, 'x'));
  EXPECT_NE(errorOf([&] { readMesh(stl); }).find(stl + ": not an STL file"), std::string::npos);
  const std::string obj = writeTempFile("bad.obj", "v 0 0 0\nf 1 2 3\n");
  EXPECT_NE(errorOf([&] { readMesh(obj); }).find("line 2: vertex index 2 out of range"),
            std::string::npos);
}

TEST(PointsFile, ReadsQhullOutputAndRejectsShortFiles) {
  const auto p = readPointsFile(writeTempFile("hull.txt", "3\n2 1 1\n0 0 1\n1 2 3\n3 0 1 2\n"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1], Eigen::Vector3d(1, 2, 3));
  const std::string short_file = writeTempFile("short.txt", "3\n3\n0 0 0\n1 1\n");
  EXPECT_NE(errorOf([&] { readPointsFile(short_file); }).find("point 2 of 3: expected three"),
            std::string::npos);
}

TEST(MeshPaths, PackageUrisResolveUpwardsOrFromTheConfiguration) {
  const fs::path root =
      fs::path(writeNested("pkg/meshes/part.stl", "solid x\n")).parent_path().parent_path();
  const std::string urdf = writeNested("pkg/urdf/robot.urdf", "<robot/>");
  EXPECT_EQ(resolveMeshPath("package://robot_description/meshes/part.stl", urdf, {}),
            (root / "meshes" / "part.stl").string());
  EXPECT_EQ(resolveMeshPath("../meshes/part.stl", urdf, {}),
            (root / "meshes" / "part.stl").string());
  MeshSources sources;
  sources.packages = {{"other", (root / "meshes").string()}};
  EXPECT_EQ(resolveMeshPath("package://other/part.stl", urdf, sources),
            (root / "meshes" / "part.stl").string());
  const std::string msg =
      errorOf([&] { resolveMeshPath("package://robot_description/meshes/gone.stl", urdf, {}); });
  EXPECT_NE(
      msg.find("mesh 'package://robot_description/meshes/gone.stl': no meshes/gone.stl under"),
      std::string::npos)
      << msg;
  EXPECT_NE(msg.find("meshes.packages.robot_description"), std::string::npos) << msg;
}

TEST(MeshCollisionPoints, ScaleAppliedAndLinkNamedInErrors) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::kMesh;
  s.link = "forearm";
  s.mesh_file = "package://p/hull_me.obj";
  s.mesh_scale = Eigen::Vector3d(1, 2, 3);
  MeshSources sources;
  sources.collision_hulls = writeNested("hulls/hull_me-ch.txt", "3\n1\n1 1 1\n");
  sources.collision_hulls.replace(sources.collision_hulls.find("hull_me"), 7, "{stem}");
  const auto p = meshCollisionPoints(s, "/nowhere/robot.urdf", sources);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], Eigen::Vector3d(1, 2, 3));
  const std::string msg = errorOf([&] { meshCollisionPoints(s, "/nowhere/robot.urdf", {}); });
  EXPECT_EQ(
      msg.rfind("link 'forearm': collision mesh 'package://p/hull_me.obj': no hull_me.obj", 0), 0u)
      << msg;
}

/// max over the points of d · p: equal for two point sets with the same convex hull.
double support(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& d) {
  double s = -1e300;
  for (const auto& p : points) s = std::max(s, d.dot(p));
  return s;
}

TEST(MeshReaders, Jvrc1CollisionMeshesHaveTheShippedHulls) {
  // Every COLLADA collision mesh of JVRC-1 against the hull mc_rtc's tools computed from it
  // (convex/jvrc1/<mesh>-ch.txt): the same support function in 200 directions, to the hull
  // file's 1e-6 m print precision. This holds the COLLADA reader (its node matrices scale
  // centimetres to metres) against an independent reading of the same files.
  const Model model = buildModelFromUrdf(jvrc1Urdf());
  const std::string folder = std::string(MCID_SOURCE_ROOT) + "/data/robots/jvrc1/";
  SeededRng rng(3);
  int meshes = 0;
  for (const Body& body : model.bodies()) {
    for (const CollisionShape& s : body.collisions) {
      ASSERT_EQ(s.kind, CollisionShape::Kind::kMesh);
      const auto vertices = meshCollisionPoints(s, jvrc1Urdf(), {});
      const std::string stem = fs::path(s.mesh_file).stem().string();
      const auto hull = readPointsFile(folder + "convex/jvrc1/" + stem + "-ch.txt");
      double worst = 0.0;
      for (int k = 0; k < 200; ++k) {
        const Eigen::Vector3d d = rng.uniformVector(3).normalized();
        worst = std::max(worst, std::abs(support(vertices, d) - support(hull, d)));
      }
      EXPECT_LT(worst, 2e-6) << stem;
      ++meshes;
    }
  }
  EXPECT_EQ(meshes, 35);  // 23 links with a mesh, and the 12 fingers merged into the hands
}

}  // namespace
}  // namespace mcid::test
