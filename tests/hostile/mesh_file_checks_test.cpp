// Regression tests for the hostile probe's mesh findings (issue 10): each PLY or OFF file that crashed
// assimp or vcrf, or was read as nonsense, is refused with a message naming the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "vcrf/error.h"
#include "vcrf/mesh_import.h"

namespace vcrf {
namespace {

/// Writes `contents` to a file named `name` in a fresh directory; removed with the fixture.
class MeshFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& contents) {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << contents;
    return file;
  }
  /// The InputError message of importing `file`, or "imported".
  static std::string refusal(const std::filesystem::path& file) {
    try {
      (void)import_mesh(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "imported";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_ = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("vcrf_hostile_mesh_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(d);
    return d;
  }();
};

std::string ascii_ply(const std::string& faces, int face_count = 1, int vertex_count = 3) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertex_count) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(face_count) +
         "\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n10 0 0\n0 10 0\n" + faces;
}

TEST_F(MeshFile, PlyFaceIndexBeyondTheVerticesIsRefused) {
  const std::string msg = refusal(write("nine.ply", ascii_ply("3 0 1 9\n")));
  EXPECT_NE(msg.find("face 0 names vertex 9"), std::string::npos) << msg;
  EXPECT_NE(msg.find("3 vertices"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyNegativeFaceIndexIsRefused) {
  const std::string msg = refusal(write("negative.ply", ascii_ply("3 0 -1 2\n")));
  EXPECT_NE(msg.find("names vertex -1"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyHugeFaceIndexIsRefused) {
  const std::string msg = refusal(write("huge.ply", ascii_ply("3 0 1 2147483647\n")));
  EXPECT_NE(msg.find("names vertex 2147483647"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyIndexBeyondTheVerticesInAPolygonIsRefusedBeforeTriangulation) {
  // A quad goes through assimp's triangulation, which indexes the vertices itself.
  const std::string msg = refusal(write("quad.ply", ascii_ply("4 0 1 2 700000000\n")));
  EXPECT_NE(msg.find("names vertex 700000000"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyTruncatedFaceIndexIsRefused) {
  const std::string msg = refusal(write("cut.ply", ascii_ply("3 0 1")));
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyTruncatedVertexDataIsNotReadAsCoordinates) {
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n10 0 0\n0 10 0\n3 0 1 2\n";
  const std::string msg = refusal(write("short.ply", text));
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyBinaryFaceIndexBeyondTheVerticesIsRefused) {
  std::string text = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 10, 0, 0, 0, 10, 0};
  text.append(reinterpret_cast<const char*>(v), sizeof v);
  const int idx[3] = {0, 1, 9};
  text.push_back(3);
  text.append(reinterpret_cast<const char*>(idx), sizeof idx);
  const std::string msg = refusal(write("binary.ply", text));
  EXPECT_NE(msg.find("face 0 names vertex 9"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyHeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeReading) {
  const std::string msg = refusal(write("claims.ply", ascii_ply("3 0 1 2\n", 1, 2000000000)));
  EXPECT_NE(msg.find("more elements than the file holds"), std::string::npos) << msg;
}

TEST_F(MeshFile, PlyGoodFileStillImports) {
  const ImportedMesh m = import_mesh(write("good.ply", ascii_ply("3 0 1 2\n")));
  EXPECT_EQ(m.mesh.triangles.size(), 1u);
}

TEST_F(MeshFile, OffClaimingTwoBillionVerticesIsRefusedWithoutReading) {
  // The probe's 45-byte file: assimp reserved what the header claimed and grew without bound.
  const std::filesystem::path f = write("claims.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ASSERT_LT(std::filesystem::file_size(f), 50u);
  const std::string msg = refusal(f);
  EXPECT_NE(msg.find("claims 2000000000 vertices"), std::string::npos) << msg;
}

TEST_F(MeshFile, OffHeaderClaimingMoreFacesThanItHoldsIsRefused) {
  // assimp's TriangulateProcess aborted (SIGABRT) on this.
  const std::string msg = refusal(write("faces.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 3 2\n"));
  EXPECT_NE(msg.find("truncated: 1 of the 3 faces"), std::string::npos) << msg;
}

TEST_F(MeshFile, OffTruncatedVerticesAreNotReadAsCoordinates) {
  const std::string msg = refusal(write("verts.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  // The face line reads as a fourth vertex; then the face is missing.
  EXPECT_NE(msg.find("truncated: 0 of the 1 faces"), std::string::npos) << msg;
}

TEST_F(MeshFile, OffFaceIndexBeyondTheVerticesIsRefused) {
  const std::string msg = refusal(write("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"));
  EXPECT_NE(msg.find("names vertex '9'"), std::string::npos) << msg;
}

TEST_F(MeshFile, OffGoodFileStillImports) {
  const ImportedMesh m = import_mesh(write("good.off", "OFF\n# a comment\n4 2 0\n0 0 0\n10 0 0\n0 10 0\n10 10 0\n3 0 1 2\n3 1 3 2\n"));
  EXPECT_EQ(m.mesh.triangles.size(), 2u);
}

TEST_F(MeshFile, VertexBeyondTheCoordinateBoundIsRefused) {
  const std::string msg = refusal(write("far.off", "OFF\n3 1 0\n0 0 0\n1e30 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_NE(msg.find("too far out"), std::string::npos) << msg;
}

}  // namespace
}  // namespace vcrf
