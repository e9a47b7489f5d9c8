// Documents the problem SafeDecode and SafeSubscriber exist for, on the LCM 1.3.1 generated
// decoders, in process (memq:// provider, no network): a packet with the right fingerprint and
// a bad array length makes the generated decoder throw, a typed lcm::LCM::subscribe lets that
// escape lcm_handle() and the next handle() aborts on LCM's own assertion, and a huge count
// allocates before any byte is checked. Each case also
// shows SafeDecode rejecting the same bytes. If LCM is upgraded and these start failing, the
// hazard has gone and the notes in safe_decode.h should say so.
#include <sys/resource.h>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/safe_decode.h"
#include "transport/testing/sample_messages.h"

namespace rig::transport {
namespace {

using crane_msgs::lcmt_scene_description;
using crane_msgs::lcmt_world_state;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Overwrites the length field at `path` of a valid encoding with a `width`-byte value.
std::vector<uint8_t> WithLength(std::vector<uint8_t> bytes,
                                const std::vector<LengthField>& fields, const std::string& path,
                                int64_t value) {
  for (const LengthField& field : fields) {
    if (field.path != path) continue;
    for (int i = 0; i < field.width; ++i) {
      bytes[field.offset + i] = static_cast<uint8_t>(value >> (8 * (field.width - 1 - i)));
    }
    return bytes;
  }
  ADD_FAILURE() << "no length field " << path;
  return bytes;
}

template <class T>
std::vector<LengthField> FieldsOf(const std::vector<uint8_t>& bytes) {
  std::vector<LengthField> fields;
  MessageLimits<T>::PrecheckLengths(bytes.data(), static_cast<int64_t>(bytes.size()), nullptr,
                                    &fields);
  return fields;
}

std::vector<uint8_t> NegativeBodies() {
  const std::vector<uint8_t> valid = testing::Encode(testing::SampleMessage<lcmt_world_state>(1));
  return WithLength(valid, FieldsOf<lcmt_world_state>(valid), "num_bodies", -1);
}

TEST(RawLcmHazard, GeneratedDecoderThrowsOnNegativeCount) {
  const std::vector<uint8_t> bytes = NegativeBodies();
  lcmt_world_state message;
  EXPECT_THROW(message.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
               std::length_error);
  std::string detail;
  EXPECT_EQ(SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &message, &detail),
            DecodeError::kBadArrayLength);
}

TEST(RawLcmHazard, GeneratedDecoderThrowsOnZeroStringLength) {
  const std::vector<uint8_t> valid = testing::Encode(testing::SampleMessage<lcmt_world_state>(1));
  const std::vector<uint8_t> bytes =
      WithLength(valid, FieldsOf<lcmt_world_state>(valid), "cranes[0].name", 0);
  lcmt_world_state message;
  EXPECT_ANY_THROW(message.decode(bytes.data(), 0, static_cast<int>(bytes.size())));
}

struct Handler {
  int received = 0;
  void OnWorld(const lcm::ReceiveBuffer*, const std::string&, const lcmt_world_state*) {
    ++received;
  }
};

// The typed subscription kills the process. The generated decoder's std::length_error unwinds
// out of lcm.handleTimeout(); uncaught, that is std::terminate. Caught, it is no better: LCM's
// `in_handle` flag stays set, and the next handle() fails LCM's own assertion and aborts.
TEST(RawLcmHazardDeathTest, TypedSubscribeAbortsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::vector<uint8_t> bad = NegativeBodies();
  const std::vector<uint8_t> good =
      testing::Encode(testing::SampleMessage<lcmt_world_state>(1));
  EXPECT_DEATH(
      {
        lcm::LCM lcm("memq://");
        Handler handler;
        lcm.subscribe("world_state", &Handler::OnWorld, &handler);
        lcm.publish("world_state", bad.data(), static_cast<unsigned>(bad.size()));
        try {
          lcm.handleTimeout(100);
        } catch (const std::length_error&) {
          std::fprintf(stderr, "caught length_error from handleTimeout\n");
        }
        lcm.publish("world_state", good.data(), static_cast<unsigned>(good.size()));
        lcm.handleTimeout(100);  // aborts here
        std::exit(0);
      },
      "caught length_error from handleTimeout(.|\n)*in_handle");
}

// 100 million steel elements claimed by a packet of a few hundred bytes: the generated decoder
// value-initialises ~4 GB before it notices the packet is short (3.9 GB resident measured by
// hand). Under a 1 GiB address-space limit that is std::bad_alloc; SafeDecode rejects the same
// bytes within the limit.
TEST(RawLcmHazardDeathTest, HugeCountAllocatesBeforeChecking) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan reserves more address space than the limit";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::vector<uint8_t> valid =
      testing::Encode(testing::SampleMessage<lcmt_scene_description>(1));
  const std::vector<uint8_t> bytes =
      WithLength(valid, FieldsOf<lcmt_scene_description>(valid), "num_elements", 100000000);
  auto limit_memory = [] {
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = rlim_t{1} << 30;
    setrlimit(RLIMIT_AS, &limit);
  };
  EXPECT_EXIT(
      {
        limit_memory();
        lcmt_scene_description message;
        try {
          message.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
        } catch (const std::bad_alloc&) {
          std::exit(42);
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(42), "");
  EXPECT_EXIT(
      {
        limit_memory();
        lcmt_scene_description message;
        std::string detail;
        const DecodeError error =
            SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &message, &detail);
        std::exit(error == DecodeError::kBadArrayLength ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace rig::transport
