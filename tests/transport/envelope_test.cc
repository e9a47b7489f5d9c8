// Signed envelopes, the roster and key files: every way a message can be forged, replayed,
// moved or misattributed is refused with its own reason; files are read strictly.
#include "transport/envelope.h"

#include <gtest/gtest.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <fstream>
#include <string>

#include "config/yaml_reader.h"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/keys.h"
#include "transport/publisher.h"
#include "transport/roster.h"

namespace rig::transport {
namespace {

const std::string kDir = RIG_TEST_WORK_DIR;

struct Session {
  MemberKey physics = GenerateKey("physics");
  MemberKey a = GenerateKey("station-a");
  MemberKey b = GenerateKey("station-b");
  Roster roster;
  explicit Session(const std::string& id = RandomSessionId()) {
    roster.session_id = id;
    roster.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
    roster.members = {{"physics", Role::kPhysics, "", physics.public_key()},
                      {"station-a", Role::kOperator, "main", a.public_key()},
                      {"station-b", Role::kOperator, "tail", b.public_key()}};
  }
};

crane_msgs::lcmt_operator_command Command(const std::string& station) {
  crane_msgs::lcmt_operator_command c{};
  c.station_id = station;
  c.sequence = 1;
  c.dead_man = 1;
  c.hoist_up = 0.5f;
  return c;
}

// Opens `bytes` received on `channel`; returns the verdict.
DecodeError Open(Verifier* v, const std::string& channel, const std::vector<uint8_t>& bytes, int64_t now_us = 0,
                 const RosterMember** sender = nullptr) {
  const uint8_t* payload = nullptr;
  int64_t size = 0;
  const RosterMember* who = nullptr;
  const DecodeError e = v->Open(channel, bytes.data(), static_cast<int64_t>(bytes.size()), now_us, &payload, &size,
                                &who, nullptr);
  if (sender != nullptr) *sender = who;
  return e;
}

std::vector<uint8_t> Seal(Signer* s, const std::string& channel, const crane_msgs::lcmt_operator_command& m) {
  const std::vector<uint8_t>* out = nullptr;
  EXPECT_TRUE(s->Seal(channel, m, 0, &out));
  return *out;
}

TEST(EnvelopeTest, ASignedMessageOpensToItsPayloadAndSender) {
  Session s;
  Signer a(s.roster, s.a);
  Verifier v(s.roster);
  const auto bytes = Seal(&a, kOperatorCommandChannel, Command("station-a"));
  const uint8_t* payload = nullptr;
  int64_t size = 0;
  const RosterMember* sender = nullptr;
  ASSERT_EQ(v.Open(kOperatorCommandChannel, bytes.data(), static_cast<int64_t>(bytes.size()), 0, &payload, &size,
                   &sender, nullptr),
            DecodeError::kOk);
  ASSERT_NE(sender, nullptr);
  EXPECT_EQ(sender->id, "station-a");
  crane_msgs::lcmt_operator_command back;
  ASSERT_EQ(SafeDecode(payload, size, &back, nullptr), DecodeError::kOk);
  EXPECT_FLOAT_EQ(back.hoist_up, 0.5f);
}

TEST(EnvelopeTest, TamperedPayloadOrSignatureIsABadSignature) {
  Session s;
  Signer a(s.roster, s.a);
  Verifier v(s.roster);
  auto bytes = Seal(&a, kOperatorCommandChannel, Command("station-a"));
  auto tampered = bytes;
  tampered[tampered.size() - 64 - 10] ^= 0x01;  // a byte of the payload (hoist_up)
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, tampered), DecodeError::kBadSignature);
  tampered = bytes;
  tampered.back() ^= 0x80;  // the signature
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, tampered), DecodeError::kBadSignature);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, bytes), DecodeError::kOk) << "a refused copy must not burn the counter";
}

TEST(EnvelopeTest, ReplayedOrOlderCountersAreRefused) {
  Session s;
  Signer a(s.roster, s.a);
  Verifier v(s.roster);
  const auto first = Seal(&a, kOperatorCommandChannel, Command("station-a"));
  const auto second = Seal(&a, kOperatorCommandChannel, Command("station-a"));
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, second), DecodeError::kOk);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, second), DecodeError::kReplayed);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, first), DecodeError::kReplayed);
}

TEST(EnvelopeTest, AHugeCounterFromAForgerLocksNobodyOut) {
  Session s;
  Signer a(s.roster, s.a);
  Signer forger(s.roster, s.b, /*first_counter=*/INT64_MAX - 10);
  Verifier v(s.roster);
  // station-b's key, station-a's name: an envelope built by hand with a huge counter.
  crane_msgs::lcmt_envelope e{};
  e.session_id = s.roster.session_id;
  e.sender = "station-a";
  e.counter = INT64_MAX - 1;
  e.utime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
                .count();
  const auto inner = Seal(&forger, kOperatorCommandChannel, Command("station-a"));
  crane_msgs::lcmt_envelope opened;
  ASSERT_EQ(SafeDecode(inner.data(), static_cast<int64_t>(inner.size()), &opened, nullptr), DecodeError::kOk);
  e.payload = opened.payload;
  e.payload_size = opened.payload_size;
  std::vector<uint8_t> msg;
  SignedBytes(kOperatorCommandChannel, e.session_id, e.sender, e.counter, e.utime, e.payload.data(), e.payload_size,
              &msg);
  crypto_sign_detached(e.signature, nullptr, msg.data(), msg.size(), s.b.secret.data());
  std::vector<uint8_t> bytes(static_cast<size_t>(e.getEncodedSize()));
  e.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, bytes), DecodeError::kBadSignature)
      << "signed with another station's key";
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, Seal(&a, kOperatorCommandChannel, Command("station-a"))),
            DecodeError::kOk)
      << "the forger's counter must not have advanced station-a's";
}

TEST(EnvelopeTest, OtherSessionsAndUnknownSendersAreRefused) {
  Session s, other;
  Signer a_elsewhere(other.roster, other.a);
  Verifier v(s.roster);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, Seal(&a_elsewhere, kOperatorCommandChannel, Command("station-a"))),
            DecodeError::kWrongSession);
  // The same session id but the other rig's keys (a roster copied with its id): bad signature.
  Session twin(s.roster.session_id);
  Signer a_twin(twin.roster, twin.a);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, Seal(&a_twin, kOperatorCommandChannel, Command("station-a"))),
            DecodeError::kBadSignature);
  Roster with_c = s.roster;
  const MemberKey c = GenerateKey("station-c");
  with_c.members.push_back({"station-c", Role::kOperator, "main", c.public_key()});
  Signer stranger(with_c, c);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, Seal(&stranger, kOperatorCommandChannel, Command("station-c"))),
            DecodeError::kUnknownSender);
}

TEST(EnvelopeTest, RolesArePerChannelAndTheChannelIsSigned) {
  Session s;
  Signer a(s.roster, s.a);
  Signer physics(s.roster, s.physics);
  Verifier v(s.roster);
  crane_msgs::lcmt_world_state ws{};
  const std::vector<uint8_t>* out = nullptr;
  ASSERT_TRUE(a.Seal(kWorldStateChannel, ws, 0, &out));
  EXPECT_EQ(Open(&v, kWorldStateChannel, *out), DecodeError::kNotAllowed) << "an operator publishing world states";
  ASSERT_TRUE(physics.Seal(kWorldStateChannel, ws, 0, &out));
  const std::vector<uint8_t> state = *out;
  EXPECT_EQ(Open(&v, kEventsChannel, state), DecodeError::kBadSignature) << "moved from world_state to events";
  EXPECT_EQ(Open(&v, kWorldStateChannel, state), DecodeError::kOk);
}

TEST(EnvelopeTest, PlainMessagesAreUnsigned) {
  Session s;
  Verifier v(s.roster);
  const auto c = Command("station-a");
  std::vector<uint8_t> plain(static_cast<size_t>(c.getEncodedSize()));
  c.encode(plain.data(), 0, static_cast<int>(plain.size()));
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, plain), DecodeError::kUnsigned);
}

TEST(EnvelopeTest, AFloodIsCutAtTheSignatureBudget) {
  Session s;
  Signer a(s.roster, s.a);
  VerifierSettings settings;
  settings.good_budget_per_s = 100;  // a runaway member: its own good messages are capped
  Verifier v(s.roster, settings);
  int ok = 0, limited = 0;
  for (int i = 0; i < 300; ++i) {
    const DecodeError e = Open(&v, kOperatorCommandChannel, Seal(&a, kOperatorCommandChannel, Command("station-a")),
                               1000000 + i);  // 300 messages within 0.3 ms
    ok += e == DecodeError::kOk;
    limited += e == DecodeError::kRateLimited;
  }
  EXPECT_EQ(ok, 200) << "burst of twice the budget";
  EXPECT_EQ(limited, 100);
  EXPECT_EQ(Open(&v, kOperatorCommandChannel, Seal(&a, kOperatorCommandChannel, Command("station-a")), 2000000),
            DecodeError::kOk)
      << "the budget refills with time";
}

// Forged envelopes in station-a's name (random signatures, its real session id), 3000 a second,
// around its genuine 50 Hz commands: every genuine one still passes, the forger's cost is capped.
TEST(EnvelopeTest, ForgeriesInAMembersNameNeitherLockItOutNorCostUnboundedCpu) {
  Session s;
  Signer a(s.roster, s.a);
  Verifier v(s.roster);
  std::mt19937_64 random(7);
  auto forged = [&](int64_t counter) {
    auto bytes = Seal(&a, kOperatorCommandChannel, Command("station-a"));
    crane_msgs::lcmt_envelope e;
    SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &e, nullptr);
    e.counter = counter;
    for (auto& b : e.signature) b = static_cast<uint8_t>(random());
    std::vector<uint8_t> out(static_cast<size_t>(e.getEncodedSize()));
    e.encode(out.data(), 0, static_cast<int>(out.size()));
    return out;
  };
  int genuine_ok = 0, checked_forgeries = 0, forgeries = 0;
  int64_t now_us = 1000000;
  for (int tick = 0; tick < 100; ++tick) {  // 2 s
    for (int k = 0; k < 60; ++k) {           // 60 forgeries per 20 ms = 3000 per second
      now_us += 333;
      const int64_t counter = static_cast<int64_t>(random() >> 2);  // a blind forger's counter
      const DecodeError e = Open(&v, kOperatorCommandChannel, forged(counter), now_us);
      ++forgeries;
      checked_forgeries += e == DecodeError::kBadSignature;
      EXPECT_NE(e, DecodeError::kOk);
    }
    genuine_ok += Open(&v, kOperatorCommandChannel, Seal(&a, kOperatorCommandChannel, Command("station-a")), now_us) ==
                  DecodeError::kOk;
  }
  EXPECT_EQ(genuine_ok, 100) << "genuine commands were refused during the flood";
  EXPECT_LE(checked_forgeries, 200 + 100 * 2 + 10) << "forgeries checked: " << checked_forgeries << " of " << forgeries;
  EXPECT_EQ(v.bad_signatures("station-a"), checked_forgeries);
}

TEST(EnvelopeTest, AnOldRecordingIsRefusedByItsSignedTime) {
  Session s;
  Signer a(s.roster, s.a);
  const int64_t long_ago = std::chrono::duration_cast<std::chrono::microseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count() -
                           3600LL * 1000000;
  const std::vector<uint8_t>* out = nullptr;
  ASSERT_TRUE(a.Seal(kOperatorCommandChannel, Command("station-a"), long_ago, &out));
  const std::vector<uint8_t> old = *out;
  Verifier fresh(s.roster);  // a receiver that restarted: it remembers no counter
  EXPECT_EQ(Open(&fresh, kOperatorCommandChannel, old), DecodeError::kReplayed);
  VerifierSettings log;
  log.max_age_s = 0;  // reading a recorded log: time is not checked
  Verifier reader(s.roster, log);
  EXPECT_EQ(Open(&reader, kOperatorCommandChannel, old), DecodeError::kOk);
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = kDir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(KeysTest, AKeyFileReadableByOthersIsRefused) {
  const std::string path = kDir + "/open.key";
  std::remove(path.c_str());
  WriteSecretKey(path, GenerateKey("station-a"));
  EXPECT_EQ(LoadSecretKey(path).id, "station-a");
  ::chmod(path.c_str(), 0644);
  try {
    LoadSecretKey(path);
    FAIL() << "a 0644 key file was accepted";
  } catch (const KeyError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": private key file has mode 0644: it must not be readable by group or others (chmod 600)");
  }
  EXPECT_THROW(WriteSecretKey(path, GenerateKey("x")), KeyError) << "an existing key file was overwritten";
}

TEST(KeysTest, ALinkedOrCorruptKeyFileIsRefused) {
  const std::string path = kDir + "/real.key", link = kDir + "/link.key";
  std::remove(path.c_str());
  std::remove(link.c_str());
  MemberKey key = GenerateKey("station-a");
  WriteSecretKey(path, key);
  ASSERT_EQ(::symlink(path.c_str(), link.c_str()), 0);
  try {
    LoadSecretKey(link);
    FAIL() << "a key file behind a symbolic link was accepted";
  } catch (const KeyError& e) {
    EXPECT_EQ(std::string(e.what()), link + ": the private key must not be a symbolic link");
  }
  // The public half of the secret key no longer matches its seed (one byte flipped).
  const std::string bad = kDir + "/corrupt.key";
  std::remove(bad.c_str());
  key.secret[40] ^= 1;
  WriteSecretKey(bad, key);
  try {
    LoadSecretKey(bad);
    FAIL() << "a corrupt key file was accepted";
  } catch (const KeyError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": secret_key's public half does not match its seed: a corrupt key file");
  }
}

TEST(RosterTest, IdsThatCouldNameOtherFilesOrBreakListsAreRefused) {
  for (const char* id : {"../physics", "a/b", "a,b", "a b", "..", "", "x:y"}) EXPECT_FALSE(ValidMemberId(id)) << id;
  for (const char* id : {"station-a", "render.station_b", "A9"}) EXPECT_TRUE(ValidMemberId(id)) << id;
  EXPECT_FALSE(ValidMemberId(std::string(65, 'a')));
}

TEST(RosterTest, ErrorsNameFileLineKeyAndRule) {
  const std::string hex(64, 'a');
  auto expect_error = [&](const std::string& text, const std::string& want) {
    const std::string path = Write("roster_bad.yaml", text);
    try {
      LoadRoster(path);
      FAIL() << "accepted:\n" << text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    }
  };
  const std::string head = "roster:\n  session_id: 0123456789abcdef\n  lcm_url: udpm://239.255.76.67:7667?ttl=0\n  members:\n";
  expect_error(head + "    - {id: a, role: operator, public_key: " + hex + "}\n",
               ":5: key 'roster.members[0].crane': an operator needs the crane it drives");
  expect_error(head + "    - {id: a, role: physics, public_key: " + hex + "}\n    - {id: a, role: observer, public_key: " +
                   hex + "}\n",
               ":6: key 'roster.members[1].id': 'a' is already a member");
  expect_error(head + "    - {id: a, role: physics, public_key: abc}\n",
               "key 'roster.members[0].public_key': expected 64 hex digits");
  expect_error(head + "    - {id: a, role: king, public_key: " + hex + "}\n", "unknown role 'king'");
  expect_error("roster:\n  session_id: 0123456789abcdef\n  lcm_url: udpm://239.255.76.67:7667?ttl=5\n  members: []\n",
               "key 'roster.lcm_url'");
}

TEST(RosterTest, WrittenRosterReadsBack) {
  Session s;
  const std::string path = kDir + "/roster_ok.yaml";
  std::remove(path.c_str());
  WriteRoster(s.roster, path);
  EXPECT_THROW(WriteRoster(s.roster, path), std::runtime_error) << "an existing roster was overwritten";
  const Roster back = LoadRoster(path);
  EXPECT_EQ(back.session_id, s.roster.session_id);
  ASSERT_EQ(back.members.size(), 3u);
  EXPECT_EQ(back.members[1].crane, "main");
  EXPECT_EQ(back.members[2].public_key, s.b.public_key());
  EXPECT_TRUE(MayPublish(Role::kOperator, kOperatorCommandChannel));
  EXPECT_FALSE(MayPublish(Role::kOperator, kWorldStateChannel));
  EXPECT_FALSE(MayPublish(Role::kObserver, kOperatorCommandChannel));
  EXPECT_TRUE(MayPublish(Role::kSupervisor, kSessionNoticeChannel));
  EXPECT_TRUE(MayPublish(Role::kPhysics, kInstructorEventsChannel));
  EXPECT_FALSE(MayPublish(Role::kOperator, kInstructorEventsChannel));
  EXPECT_TRUE(MayPublish(Role::kPhysics, kInputJournalChannel));
  EXPECT_FALSE(MayPublish(Role::kInstructor, kInputJournalChannel));
}

}  // namespace
}  // namespace rig::transport
