// The on-disk ObjectKnowledge cache: hits return exactly what was computed,
// the key follows every input, and a damaged file is never trusted.
#include <tandem/planner/object/knowledge_cache.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

namespace fs = std::filesystem;
using tandem::planner::CacheOutcome;
using tandem::planner::CacheStatus;
using tandem::planner::computeObjectKnowledge;
using tandem::planner::KnowledgeCache;
using tandem::planner::KnowledgeCacheOptions;
using tandem::planner::knowledgeKey;
using tandem::planner::KnowledgeParams;
using tandem::planner::ObjectKnowledge;

bool samePose(const tandem::twin::Pose& a, const tandem::twin::Pose& b) {
  return (a.matrix().array() == b.matrix().array()).all();
}

// Exact equality of every number, field by field (not through the
// serialiser, so a field the serialiser forgets would show here).
void expectIdentical(const ObjectKnowledge& a, const ObjectKnowledge& b) {
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_TRUE(samePose(a.grasps[i].X_object_tool, b.grasps[i].X_object_tool)) << "grasp " << i;
    EXPECT_EQ(a.grasps[i].width, b.grasps[i].width);
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score);
    EXPECT_EQ(a.grasps[i].com_distance, b.grasps[i].com_distance);
    EXPECT_EQ(a.grasps[i].antipodal_quality, b.grasps[i].antipodal_quality);
  }
  ASSERT_EQ(a.placements.size(), b.placements.size());
  for (std::size_t i = 0; i < a.placements.size(); ++i) {
    const auto& p = a.placements[i];
    const auto& q = b.placements[i];
    EXPECT_TRUE((p.contact_normal.array() == q.contact_normal.array()).all()) << "placement " << i;
    EXPECT_TRUE(samePose(p.X_plane_object, q.X_plane_object)) << "placement " << i;
    ASSERT_EQ(p.footprint.size(), q.footprint.size());
    for (std::size_t j = 0; j < p.footprint.size(); ++j)
      EXPECT_TRUE((p.footprint[j].array() == q.footprint[j].array()).all());
    EXPECT_EQ(p.stability, q.stability);
    EXPECT_EQ(p.facet, q.facet);
    EXPECT_EQ(p.com_height, q.com_height);
  }
  ASSERT_EQ(a.hand_grasps.size(), b.hand_grasps.size());
  for (std::size_t i = 0; i < a.hand_grasps.size(); ++i) {
    const auto& g = a.hand_grasps[i];
    const auto& h = b.hand_grasps[i];
    EXPECT_TRUE(samePose(g.X_object_hand, h.X_object_hand)) << "hand grasp " << i;
    EXPECT_EQ(g.kind, h.kind);
    EXPECT_EQ(g.aperture, h.aperture);
    EXPECT_EQ(g.score, h.score);
    EXPECT_EQ(g.palm_distance, h.palm_distance);
    EXPECT_EQ(g.com_distance, h.com_distance);
    EXPECT_EQ(g.antipodal_quality, h.antipodal_quality);
  }
  ASSERT_EQ(a.simultaneous.size(), b.simultaneous.size());
  for (std::size_t i = 0; i < a.simultaneous.size(); ++i) {
    EXPECT_EQ(a.simultaneous[i].gripper, b.simultaneous[i].gripper) << "pair " << i;
    EXPECT_EQ(a.simultaneous[i].hand, b.simultaneous[i].hand);
    EXPECT_EQ(a.simultaneous[i].clearance, b.simultaneous[i].clearance);
    EXPECT_EQ(a.simultaneous[i].score, b.simultaneous[i].score);
  }
  ASSERT_EQ(a.space_orientations.size(), b.space_orientations.size());
  for (std::size_t i = 0; i < a.space_orientations.size(); ++i) {
    EXPECT_TRUE((a.space_orientations[i].coeffs().array() == b.space_orientations[i].coeffs().array()).all())
        << "orientation " << i;
  }
}

class KnowledgeCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("tandem_knowledge_cache_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    auto mesh = tandem_test::boxMesh({0.10, 0.06, 0.04});
    object_.name = "box";
    object_.mesh = std::make_shared<const tandem::twin::TriangleMesh>(mesh);
    object_.com = {0.0, 0.0, 0.0};
    params_.grasps.surface_samples = 150;  // small: the tests are about the cache
    params_.grasps.max_grasps = 40;
    params_.hand_grasps.surface_samples = 150;
    params_.hand_grasps.max_grasps = 40;
    params_.space_orientation_resolution = 0.6;
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] KnowledgeCache cache() const { return KnowledgeCache(KnowledgeCacheOptions{dir_.string(), true}); }
  [[nodiscard]] std::string filePath() const {
    return cache().pathFor(knowledgeKey(*object_.mesh, object_.com, params_));
  }
  [[nodiscard]] std::string readAll() const {
    std::ifstream in(filePath(), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void writeAll(const std::string& bytes) const {
    std::ofstream out(filePath(), std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  // Damages the stored file with `damage`, then expects one recompute that
  // reports recomputed_corrupt with a reason containing `reason`, returns
  // the right knowledge and repairs the file.
  template <class F>
  void expectRecomputedAfter(F damage, const std::string& reason) {
    const ObjectKnowledge expected = computeObjectKnowledge(object_, params_);
    fs::remove(filePath());
    CacheOutcome o;
    (void)cache().getOrCompute(object_, params_, &o);
    ASSERT_EQ(o.status, CacheStatus::miss);
    std::string bytes = readAll();
    damage(bytes);
    writeAll(bytes);
    const ObjectKnowledge got = cache().getOrCompute(object_, params_, &o);
    EXPECT_EQ(o.status, CacheStatus::recomputed_corrupt) << toString(o.status);
    EXPECT_NE(o.detail.find(reason), std::string::npos) << o.detail;
    expectIdentical(got, expected);
    (void)cache().getOrCompute(object_, params_, &o);
    EXPECT_EQ(o.status, CacheStatus::hit) << "the damaged file is overwritten";
  }

  fs::path dir_;
  tandem::twin::ObjectSpec object_;
  KnowledgeParams params_;
};

TEST_F(KnowledgeCacheTest, MissThenHitReturnsIdenticalKnowledge) {
  CacheOutcome first, second;
  const ObjectKnowledge a = cache().getOrCompute(object_, params_, &first);
  EXPECT_EQ(first.status, CacheStatus::miss);
  EXPECT_TRUE(fs::exists(first.path));
  const ObjectKnowledge b = cache().getOrCompute(object_, params_, &second);
  EXPECT_EQ(second.status, CacheStatus::hit);
  EXPECT_EQ(second.compute_ms, 0.0);
  EXPECT_EQ(first.key, second.key);
  ASSERT_FALSE(a.grasps.empty());
  ASSERT_EQ(a.placements.size(), 6u);
  ASSERT_FALSE(a.hand_grasps.empty());
  ASSERT_FALSE(a.space_orientations.empty());
  expectIdentical(a, b);
  expectIdentical(b, computeObjectKnowledge(object_, params_));
}

TEST_F(KnowledgeCacheTest, SerialisedKnowledgeRoundTripsAndChecksTheKey) {
  const ObjectKnowledge k = computeObjectKnowledge(object_, params_);
  const std::string bytes = tandem::planner::serializeKnowledge(42, k);
  const tandem::planner::KnowledgeFileRead back = tandem::planner::parseKnowledgeFile(bytes, 42);
  ASSERT_TRUE(back.ok()) << back.why_not;
  EXPECT_TRUE(back.why_not.empty());
  expectIdentical(*back.knowledge, k);
  const tandem::planner::KnowledgeFileRead other = tandem::planner::parseKnowledgeFile(bytes, 43);
  EXPECT_FALSE(other.knowledge.has_value());
  EXPECT_EQ(other.why_not, "holds another key");
  const tandem::planner::KnowledgeFileRead cut = tandem::planner::parseKnowledgeFile(bytes.substr(0, 10), 42);
  EXPECT_FALSE(cut.ok());
  EXPECT_EQ(cut.why_not, "truncated (10 bytes)");
}

TEST_F(KnowledgeCacheTest, KeyChangesWithEveryInput) {
  const auto& mesh = *object_.mesh;
  const std::uint64_t base = knowledgeKey(mesh, object_.com, params_);
  EXPECT_EQ(base, knowledgeKey(mesh, object_.com, params_)) << "deterministic";

  auto moved = mesh;
  moved.vertices[3].x() += 1e-9;
  EXPECT_NE(base, knowledgeKey(moved, object_.com, params_)) << "one vertex";
  auto rewired = mesh;
  std::swap(rewired.triangles[0][1], rewired.triangles[0][2]);
  EXPECT_NE(base, knowledgeKey(rewired, object_.com, params_)) << "one triangle";
  EXPECT_NE(base, knowledgeKey(mesh, object_.com + Eigen::Vector3d(0, 0, 1e-6), params_)) << "com";

  const auto changed = [&](auto edit) {
    KnowledgeParams p = params_;
    edit(p);
    return knowledgeKey(mesh, object_.com, p) != base;
  };
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.gripper.max_opening += 0.001; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.gripper.palm_size.y() += 0.001; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.gripper.tcp_to_tip += 0.001; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.grasps.seed += 1; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.grasps.surface_samples += 1; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.grasps.dedup_angle += 0.01; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.placements.com_margin += 0.001; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.placements.coplanar_distance *= 2.0; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.hand.palm_length += 0.001; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.hand_grasps.seed += 1; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.simultaneous.max_pairs += 1; }));
  EXPECT_TRUE(changed([](KnowledgeParams& p) { p.space_orientation_resolution += 0.01; }));
}

TEST_F(KnowledgeCacheTest, ChangedParameterIsAMissNotAStaleHit) {
  CacheOutcome o;
  (void)cache().getOrCompute(object_, params_, &o);
  ASSERT_EQ(o.status, CacheStatus::miss);
  params_.grasps.seed = 7;
  const ObjectKnowledge k = cache().getOrCompute(object_, params_, &o);
  EXPECT_EQ(o.status, CacheStatus::miss);
  expectIdentical(k, computeObjectKnowledge(object_, params_));
}

TEST_F(KnowledgeCacheTest, FlippedByteIsRecomputed) {
  expectRecomputedAfter([](std::string& b) { b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x10); },
                        "checksum");
}

TEST_F(KnowledgeCacheTest, TruncatedFileIsRecomputed) {
  expectRecomputedAfter([](std::string& b) { b.resize(b.size() / 2); }, "length");
  expectRecomputedAfter([](std::string& b) { b.resize(10); }, "truncated");
}

TEST_F(KnowledgeCacheTest, WrongMagicIsRecomputed) {
  expectRecomputedAfter([](std::string& b) { b[0] = 'X'; }, "magic");
}

TEST_F(KnowledgeCacheTest, OtherFormatVersionIsRecomputed) {
  // The version is the u32 after the 8-byte magic.
  expectRecomputedAfter([](std::string& b) { b[8] = static_cast<char>(b[8] + 1); }, "version");
}

TEST_F(KnowledgeCacheTest, UnwritableDirectoryComputesAndReportsWriteFailed) {
  // A directory below a regular file can never be created, even as root.
  fs::create_directories(dir_);
  const fs::path blocker = dir_ / "a_file";
  std::ofstream(blocker) << "not a directory";
  const KnowledgeCache blocked(KnowledgeCacheOptions{(blocker / "cache").string(), true});
  CacheOutcome o;
  const ObjectKnowledge k = blocked.getOrCompute(object_, params_, &o);
  EXPECT_EQ(o.status, CacheStatus::write_failed);
  EXPECT_FALSE(o.detail.empty());
  expectIdentical(k, computeObjectKnowledge(object_, params_));
}

TEST_F(KnowledgeCacheTest, DisabledCacheTouchesNoFiles) {
  const KnowledgeCache off(KnowledgeCacheOptions{dir_.string(), false});
  CacheOutcome o;
  const ObjectKnowledge k = off.getOrCompute(object_, params_.gripper, params_.grasps, params_.placements, &o);
  EXPECT_EQ(o.status, CacheStatus::disabled);
  EXPECT_FALSE(fs::exists(dir_));
  // The three-struct overloads leave the other parameters at their defaults.
  expectIdentical(k, computeObjectKnowledge(object_, params_.gripper, params_.grasps, params_.placements));
}

TEST_F(KnowledgeCacheTest, ObjectWithoutMeshStillThrows) {
  object_.mesh.reset();
  EXPECT_THROW((void)cache().getOrCompute(object_, params_), std::invalid_argument);
}

}  // namespace
