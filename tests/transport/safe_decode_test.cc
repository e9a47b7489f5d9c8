// SafeDecode against the whole hostile corpus, in process (no network), for every crane_msgs
// type; round trips of valid messages; the size budget of each type; and exact error texts.
#include "transport/safe_decode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_body_pose.hpp"
#include "crane_msgs/lcmt_clearance.hpp"
#include "crane_msgs/lcmt_crane_geometry.hpp"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_steel_element.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/testing/hostile_packets.h"
#include "transport/testing/sample_messages.h"

namespace rig::transport {
namespace {

using namespace crane_msgs;
using testing::Encode;
using testing::HostileKind;
using testing::HostileKindName;
using testing::HostilePacket;
using testing::LargestMessage;
using testing::MakeHostilePackets;
using testing::SampleMessage;

template <class T>
class SafeDecodeTypedTest : public ::testing::Test {};

using AllTypes = ::testing::Types<lcmt_alarm, lcmt_body_pose, lcmt_clearance, lcmt_crane_geometry,
                                  lcmt_crane_state, lcmt_heartbeat, lcmt_operator_command,
                                  lcmt_scene_description, lcmt_steel_element, lcmt_world_state, lcmt_input>;
TYPED_TEST_SUITE(SafeDecodeTypedTest, AllTypes);

// Valid samples decode and re-encode to the same bytes. This also catches a walker in
// message_walk.cc that has drifted from its .lcm file: the sample has every array and string
// non-empty, so a missing, extra or mis-sized field makes the precheck fail here.
TYPED_TEST(SafeDecodeTypedTest, ValidSamplesRoundTrip) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const TypeParam sample = SampleMessage<TypeParam>(seed);
    const std::vector<uint8_t> bytes = Encode(sample);
    TypeParam decoded;
    std::string detail;
    ASSERT_EQ(SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &decoded, &detail),
              DecodeError::kOk)
        << "seed " << seed << ": " << detail;
    EXPECT_EQ(Encode(decoded), bytes) << "seed " << seed;
  }
}

// The largest message the limits allow is accepted and fits the type's size budget.
TYPED_TEST(SafeDecodeTypedTest, LargestMessageFitsItsBudget) {
  const std::vector<uint8_t> bytes = Encode(LargestMessage<TypeParam>());
  EXPECT_LE(static_cast<int64_t>(bytes.size()), MessageLimits<TypeParam>::MaxEncodedSize());
  EXPECT_LE(MessageLimits<TypeParam>::MaxEncodedSize(), 64 * 1024);
  TypeParam decoded;
  std::string detail;
  EXPECT_EQ(SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &decoded, &detail),
            DecodeError::kOk)
      << detail;
}

// Every hostile variant is rejected with the expected reason and a detail that names the field.
TYPED_TEST(SafeDecodeTypedTest, RejectsTheHostileCorpus) {
  const std::string type_name = TypeParam::getTypeName();
  std::set<HostileKind> kinds;
  for (uint32_t seed : {1u, 2u, 3u}) {
    const std::vector<HostilePacket> corpus = MakeHostilePackets<TypeParam>({64, seed});
    ASSERT_GT(corpus.size(), 20u);
    for (size_t i = 0; i < corpus.size(); ++i) {
      const HostilePacket& packet = corpus[i];
      kinds.insert(packet.kind);
      TypeParam decoded;
      std::string detail;
      const DecodeError error = SafeDecode(packet.bytes.data(),
                                           static_cast<int64_t>(packet.bytes.size()), &decoded,
                                           &detail);
      const std::string where = std::string(HostileKindName(packet.kind)) + " #" +
                                std::to_string(i) + " (" + std::to_string(packet.bytes.size()) +
                                " bytes, field '" + packet.field + "'): " +
                                DecodeErrorName(error) + ": " + detail;
      EXPECT_NE(error, DecodeError::kOk) << where;
      if (packet.exact) {
        EXPECT_EQ(error, packet.expected) << where;
      }
      EXPECT_NE(detail.find(packet.field), std::string::npos) << where;
      EXPECT_EQ(detail.rfind(type_name + ": ", 0), 0u) << where;
    }
  }
  for (HostileKind kind : {HostileKind::kTruncated, HostileKind::kTrailingBytes,
                           HostileKind::kWrongFingerprint, HostileKind::kRandomBytes,
                           HostileKind::kRandomBody, HostileKind::kGarbage60k,
                           HostileKind::kOversize, HostileKind::kNonFinite}) {
    EXPECT_EQ(kinds.count(kind), 1u) << "corpus lacks " << HostileKindName(kind);
  }
}

// Every prefix of a valid packet, not only the spread the corpus takes.
TYPED_TEST(SafeDecodeTypedTest, RejectsEveryPrefix) {
  const std::vector<uint8_t> bytes = Encode(SampleMessage<TypeParam>(4));
  for (size_t length = 0; length < bytes.size(); ++length) {
    TypeParam decoded;
    std::string detail;
    const DecodeError error =
        SafeDecode(bytes.data(), static_cast<int64_t>(length), &decoded, &detail);
    if (length < 8) {
      EXPECT_EQ(error, DecodeError::kTooSmall) << length;
    }
    EXPECT_TRUE(error == DecodeError::kTooSmall || error == DecodeError::kDecodeFailed ||
                error == DecodeError::kBadArrayLength)
        << "prefix " << length << ": " << DecodeErrorName(error) << ": " << detail;
  }
}

// Any single byte overwritten anywhere: never a crash; if accepted, the bytes really are a
// valid message (they re-encode identically).
TYPED_TEST(SafeDecodeTypedTest, SingleByteCorruptionsAreRejectedOrExact) {
  const std::vector<uint8_t> valid = Encode(SampleMessage<TypeParam>(5));
  for (size_t position = 0; position < valid.size(); ++position) {
    for (uint8_t value : {uint8_t{0x00}, uint8_t{0x7f}, uint8_t{0x80}, uint8_t{0xff}}) {
      std::vector<uint8_t> bytes = valid;
      bytes[position] = value;
      TypeParam decoded;
      if (SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &decoded, nullptr) ==
          DecodeError::kOk) {
        EXPECT_EQ(Encode(decoded), bytes) << "byte " << position << " = " << int{value};
      }
    }
  }
}

TYPED_TEST(SafeDecodeTypedTest, NullAndNegativeSizesAreTooSmall) {
  TypeParam decoded;
  std::string detail;
  EXPECT_EQ(SafeDecode<TypeParam>(nullptr, 100, &decoded, &detail), DecodeError::kTooSmall);
  const uint8_t byte = 0;
  EXPECT_EQ(SafeDecode<TypeParam>(&byte, -5, &decoded, &detail), DecodeError::kTooSmall);
  EXPECT_EQ(SafeDecode<TypeParam>(&byte, 1, &decoded, nullptr), DecodeError::kTooSmall);
}

// Exact texts for the cases a person reads in the log most often.
std::string DetailOf(const std::vector<uint8_t>& bytes, lcmt_world_state* out) {
  std::string detail;
  SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), out, &detail);
  return detail;
}

int64_t OffsetOf(const std::vector<uint8_t>& bytes, const std::string& path) {
  std::vector<LengthField> fields;
  MessageLimits<lcmt_world_state>::PrecheckLengths(bytes.data(),
                                                   static_cast<int64_t>(bytes.size()), nullptr,
                                                   &fields);
  for (const LengthField& field : fields) {
    if (field.path == path) return field.offset;
  }
  ADD_FAILURE() << "no length field " << path;
  return 0;
}

TEST(SafeDecodeText, NamesTheFieldAndTheValue) {
  const std::vector<uint8_t> valid = Encode(SampleMessage<lcmt_world_state>(1));
  lcmt_world_state decoded;

  std::vector<uint8_t> bytes = valid;
  const int64_t bodies = OffsetOf(valid, "num_bodies");
  bytes[bodies] = 0xff;
  bytes[bodies + 1] = 0xff;
  EXPECT_EQ(DetailOf(bytes, &decoded), "lcmt_world_state: num_bodies = -1 is negative");

  bytes = valid;
  bytes[bodies] = 0x7f;
  bytes[bodies + 1] = 0xff;
  EXPECT_EQ(DetailOf(bytes, &decoded),
            "lcmt_world_state: num_bodies = 32767 exceeds the limit 256");

  bytes = valid;
  const int64_t name = OffsetOf(valid, "cranes[1].name");
  bytes[name] = bytes[name + 1] = bytes[name + 2] = bytes[name + 3] = 0;
  EXPECT_EQ(DetailOf(bytes, &decoded),
            "lcmt_world_state: string cranes[1].name length 0 is below 1 (it counts the NUL)");

  lcmt_world_state message = SampleMessage<lcmt_world_state>(1);
  message.bodies[2].position_m[1] = std::nanf("");
  EXPECT_EQ(DetailOf(Encode(message), &decoded),
            "lcmt_world_state: bodies[2].position_m[1] is nan");

  bytes = valid;
  bytes.push_back(0);
  EXPECT_EQ(DetailOf(bytes, &decoded),
            "lcmt_world_state: 1 trailing bytes after the last field (packet " +
                std::to_string(valid.size() + 1) + " bytes)");

  bytes = Encode(SampleMessage<lcmt_heartbeat>(1));
  EXPECT_NE(DetailOf(bytes, &decoded).find("is a lcmt_heartbeat packet"), std::string::npos);
}

TEST(SafeDecodeText, OperatorAxisSlack) {
  lcmt_operator_command command = SampleMessage<lcmt_operator_command>(1);
  command.hoist_up = static_cast<float>(1.0 + kAxisSlack * 0.9);
  std::string detail;
  EXPECT_EQ(MessageLimits<lcmt_operator_command>::Validate(command, &detail), DecodeError::kOk);
  command.hoist_up = -static_cast<float>(1.0 + kAxisSlack * 1.5);
  EXPECT_EQ(MessageLimits<lcmt_operator_command>::Validate(command, &detail),
            DecodeError::kOutOfRange);
  EXPECT_EQ(detail, "lcmt_operator_command: hoist_up = -1.015 is outside -1.01..1.01");
}

// Validate also guards locally built messages, whose num_* fields the encoder trusts.
TEST(SafeDecodeText, CountMustMatchTheVector) {
  lcmt_world_state message = SampleMessage<lcmt_world_state>(1);
  message.num_bodies = 5;
  std::string detail;
  EXPECT_EQ(MessageLimits<lcmt_world_state>::Validate(message, &detail),
            DecodeError::kBadArrayLength);
  EXPECT_EQ(detail, "lcmt_world_state: num_bodies = 5 but bodies has 3");
}

TEST(SafeDecodeText, EveryErrorHasAName) {
  for (int i = 0; i < kDecodeErrorCount; ++i) {
    EXPECT_STRNE(DecodeErrorName(static_cast<DecodeError>(i)), "kUnknown") << i;
  }
  EXPECT_STREQ(DecodeErrorName(DecodeError::kBadArrayLength), "kBadArrayLength");
}

TEST(SafeDecodeText, FingerprintNames) {
  EXPECT_STREQ(TypeNameOfFingerprint(lcmt_world_state::getHash()), "lcmt_world_state");
  EXPECT_STREQ(TypeNameOfFingerprint(lcmt_steel_element::getHash()), "lcmt_steel_element");
  EXPECT_EQ(TypeNameOfFingerprint(12345), nullptr);
}

}  // namespace
}  // namespace rig::transport
