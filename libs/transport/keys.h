// Ed25519 keys of the rig's roster members (libsodium's crypto_sign; no cryptography here).
//
// A private key file holds one member's id and secret key, as text:
//   # crane-rig private key of roster member 'station-a': keep it secret
//   id: station-a
//   secret_key: <128 hex digits: libsodium's 64-byte secret key (seed, then public key)>
// It must be a regular file of mode 0600 (or stricter) owned by the reader, like an ssh key:
// LoadSecretKey refuses anything readable by the group or others, naming the file and its mode.
// Private keys never travel: only public keys go into the roster (roster.h).
//
// Thread rules: every function is reentrant. InitSodium() is idempotent and thread-safe.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rig::transport {

inline constexpr int kPublicKeyBytes = 32;   // crypto_sign_PUBLICKEYBYTES
inline constexpr int kSecretKeyBytes = 64;   // crypto_sign_SECRETKEYBYTES
inline constexpr int kSignatureBytes = 64;   // crypto_sign_BYTES

using PublicKey = std::array<uint8_t, kPublicKeyBytes>;
using SecretKey = std::array<uint8_t, kSecretKeyBytes>;

// A key file that cannot be used (missing, wrong mode, malformed): the text names the file and
// what is wrong with it.
class KeyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Initialises libsodium once; throws KeyError if it cannot.
void InitSodium();

struct MemberKey {
  std::string id;      // roster member id
  SecretKey secret{};  // includes the public key in its last 32 bytes
  PublicKey public_key() const;
};

// A fresh key pair from libsodium's random generator.
MemberKey GenerateKey(const std::string& id);

// Writes a private key file with mode 0600; refuses to overwrite an existing file. KeyError on
// any failure (the text names the file and the reason).
void WriteSecretKey(const std::string& path, const MemberKey& key);

// Reads and checks a private key file (format and mode above). KeyError naming the file,
// the line and the rule on any problem.
MemberKey LoadSecretKey(const std::string& path);

// Lower-case hex of bytes, and back (false on a wrong length or a non-hex digit).
std::string ToHex(const uint8_t* bytes, size_t size);
bool FromHex(const std::string& hex, uint8_t* out, size_t size);

// 16 random bytes as 32 hex digits: a session id.
std::string RandomSessionId();
// A random non-zero 63-bit number: physics-proc's boot id.
int64_t RandomBootId();

}  // namespace rig::transport
