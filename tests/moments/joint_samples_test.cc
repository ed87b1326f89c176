#include "wsd/moments/joint_samples.h"

#include <gtest/gtest.h>

#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

// Batches of uneven sizes (tails of the 8-step blocks of the lane kernel included).
const int kCounts[] = {9, 256, 7, 1, 8, 200};

// The samples of a lone chunk, batch after batch, one vector per batch.
std::vector<std::vector<double>> Alone(const Chain& chain, Sampler sampler, long long chunk) {
  JointSampleSource source(chain, sampler, 42, chunk);
  std::vector<std::vector<double>> batches;
  for (int count : kCounts) {
    batches.emplace_back(chain.dof() * kSampleBatch, 0.0);
    source.Next(count, batches.back().data());
  }
  return batches;
}

TEST(JointSamplesTest, ALoneChunkDrawsItsSeededGeneratorInJointOrder) {
  // Chunk c: Xoshiro256(seed, c), joint after joint, θ = lower + width · u.
  const Chain chain = ResolveRobot("ur10e");
  JointSampleSource source(chain, Sampler::kPseudo, 42, 5);
  std::vector<double> theta(chain.dof() * kSampleBatch);
  source.Next(13, theta.data());
  Xoshiro256 random(42, 5);
  for (int i = 0; i < chain.dof(); ++i) {
    const double lower = chain.joint(i).lower, width = chain.joint(i).upper - lower;
    for (int s = 0; s < 13; ++s) EXPECT_EQ(theta[i * kSampleBatch + s], lower + width * random.Uniform());
  }
}

TEST(JointSamplesTest, ChunksDrawnTogetherGetTheSamplesTheyHaveAlone) {
  const Chain chain = LoadRobotFile(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.yaml");
  for (Sampler sampler : {Sampler::kPseudo, Sampler::kSobol}) {
    for (int lanes : {1, 3, kUniformLanes}) {
      const long long first = 11;
      JointSampleSource together(chain, sampler, 42, ChunkGroup{first, lanes});
      std::vector<std::vector<double>> theta(lanes, std::vector<double>(chain.dof() * kSampleBatch, 0.0));
      std::vector<double*> rows;
      for (std::vector<double>& lane : theta) rows.push_back(lane.data());
      std::vector<std::vector<std::vector<double>>> drawn(lanes);
      for (int count : kCounts) {
        together.Next(count, rows.data());
        for (int l = 0; l < lanes; ++l) drawn[l].push_back(theta[l]);
      }
      for (int l = 0; l < lanes; ++l) {
        const std::vector<std::vector<double>> alone = Alone(chain, sampler, first + l);
        for (std::size_t b = 0; b < alone.size(); ++b) {
          for (int i = 0; i < chain.dof(); ++i) {
            for (int s = 0; s < kCounts[b]; ++s) {
              ASSERT_EQ(drawn[l][b][i * kSampleBatch + s], alone[b][i * kSampleBatch + s])
                  << "sampler " << static_cast<int>(sampler) << ", lanes " << lanes << ", lane " << l << ", batch " << b
                  << ", joint " << i << ", sample " << s;
            }
          }
        }
      }
    }
  }
}

TEST(JointSamplesTest, ChunkGroupsCoverEveryChunkOnceWithEqualSizesInAGroup) {
  for (long long samples : {1LL, kSampleChunk, 3 * kSampleChunk, 20 * kSampleChunk + 5, 61 * kSampleChunk + 2000}) {
    const std::vector<ChunkGroup> groups = SampleChunkGroups(samples, kUniformLanes);
    long long next = 0;
    for (const ChunkGroup& group : groups) {
      EXPECT_EQ(group.first, next);
      EXPECT_GE(group.lanes, 1);
      EXPECT_LE(group.lanes, kUniformLanes);
      for (int l = 1; l < group.lanes; ++l)
        EXPECT_EQ(SamplesInChunk(samples, group.first + l), SamplesInChunk(samples, group.first));
      next += group.lanes;
    }
    EXPECT_EQ(next, SampleChunkCount(samples)) << samples;
  }
}

TEST(JointSamplesTest, AGroupOutsideTheLaneRangeOrOneArrayForSeveralLanesIsRefused) {
  const Chain chain = ResolveRobot("planar-3");
  EXPECT_THROW(SampleChunkGroups(10 * kSampleChunk, 0), std::invalid_argument);
  EXPECT_THROW(SampleChunkGroups(10 * kSampleChunk, kUniformLanes + 1), std::invalid_argument);
  EXPECT_THROW(JointSampleSource(chain, Sampler::kPseudo, 1, ChunkGroup{0, kUniformLanes + 1}), std::invalid_argument);
  JointSampleSource two(chain, Sampler::kPseudo, 1, ChunkGroup{0, 2});
  std::vector<double> theta(chain.dof() * kSampleBatch);
  EXPECT_THROW(two.Next(4, theta.data()), std::logic_error);
}

}  // namespace
}  // namespace wsd
