#include "transport/keys.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace rig::transport {
namespace {

std::string Errno() { return std::strerror(errno); }

}  // namespace

void InitSodium() {
  // sodium_init is thread-safe and returns 1 once already initialised.
  if (sodium_init() < 0) throw KeyError("libsodium could not be initialised");
}

PublicKey MemberKey::public_key() const {
  PublicKey pk{};
  crypto_sign_ed25519_sk_to_pk(pk.data(), secret.data());
  return pk;
}

MemberKey GenerateKey(const std::string& id) {
  InitSodium();
  MemberKey key;
  key.id = id;
  PublicKey pk{};
  crypto_sign_keypair(pk.data(), key.secret.data());
  return key;
}

void WriteSecretKey(const std::string& path, const MemberKey& key) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw KeyError(path + ": cannot create the private key file: " + Errno());
  const std::string text = "# crane-rig private key of roster member '" + key.id + "': keep it secret\n" +
                           "id: " + key.id + "\nsecret_key: " + ToHex(key.secret.data(), key.secret.size()) + "\n";
  const ssize_t written = ::write(fd, text.data(), text.size());
  const bool ok = written == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  const std::string why = ok ? "" : Errno();
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw KeyError(path + ": cannot write the private key file: " + why);
  }
}

namespace {

// Opens `path` for reading without following a symbolic link and checks, on the open file (no
// window between the check and the read), that only its owner, this user, can read it. Returns
// its text (at most 4 KiB: a key file is ~200 bytes).
std::string ReadPrivateFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const bool link = errno == ELOOP;
    throw KeyError(path + (link ? ": the private key must not be a symbolic link"
                                : ": cannot read the private key file: " + Errno()));
  }
  struct stat st{};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = "cannot read the private key file: " + Errno();
  } else if (!S_ISREG(st.st_mode)) {
    why = "the private key must be a regular file";
  } else if ((st.st_mode & 0077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    why = std::string("private key file has mode ") + mode + ": it must not be readable by group or others (chmod 600)";
  } else if (st.st_uid != ::geteuid()) {
    why = "private key file is owned by another user";
  } else if (st.st_size > 4096) {
    why = "private key file is larger than 4 KiB: not a key file";
  }
  std::string text;
  if (why.empty()) {
    char buffer[4097];
    ssize_t got = 0;
    while ((got = ::read(fd, buffer, sizeof buffer)) > 0 && text.size() <= 4096) text.append(buffer, got);
    if (got < 0) why = "cannot read the private key file: " + Errno();
  }
  ::close(fd);
  if (!why.empty()) throw KeyError(path + ": " + why);
  return text;
}

}  // namespace

MemberKey LoadSecretKey(const std::string& path) {
  std::istringstream in(ReadPrivateFile(path));
  MemberKey key;
  bool have_secret = false;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const size_t colon = line.find(": ");
    if (colon == std::string::npos) throw KeyError(where + "expected 'id: ...' or 'secret_key: ...'");
    const std::string name = line.substr(0, colon), value = line.substr(colon + 2);
    if (name == "id") {
      if (value.empty() || value.size() > 64) throw KeyError(where + "key 'id': expected 1 to 64 characters");
      key.id = value;
    } else if (name == "secret_key") {
      if (!FromHex(value, key.secret.data(), key.secret.size())) {
        throw KeyError(where + "key 'secret_key': expected 128 hex digits");
      }
      have_secret = true;
    } else {
      throw KeyError(where + "unknown key '" + name + "'");
    }
  }
  if (key.id.empty() || !have_secret) throw KeyError(path + ": needs both 'id' and 'secret_key'");
  InitSodium();
  // An Ed25519 secret key is its 32-byte seed followed by the public key: the public half must
  // be the one the seed makes, or signatures would not verify against the roster (a corrupt or
  // hand-edited file).
  PublicKey pk{};
  SecretKey again{};
  crypto_sign_seed_keypair(pk.data(), again.data(), key.secret.data());
  const bool same = sodium_memcmp(again.data(), key.secret.data(), key.secret.size()) == 0;
  sodium_memzero(again.data(), again.size());
  if (!same) throw KeyError(path + ": secret_key's public half does not match its seed: a corrupt key file");
  return key;
}

std::string ToHex(const uint8_t* bytes, size_t size) {
  static const char* const kDigits = "0123456789abcdef";
  std::string out(2 * size, '0');
  for (size_t i = 0; i < size; ++i) {
    out[2 * i] = kDigits[bytes[i] >> 4];
    out[2 * i + 1] = kDigits[bytes[i] & 15];
  }
  return out;
}

bool FromHex(const std::string& hex, uint8_t* out, size_t size) {
  if (hex.size() != 2 * size) return false;
  auto digit = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (size_t i = 0; i < size; ++i) {
    const int hi = digit(hex[2 * i]), lo = digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    out[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  return true;
}

std::string RandomSessionId() {
  InitSodium();
  uint8_t bytes[16];
  randombytes_buf(bytes, sizeof bytes);
  return ToHex(bytes, sizeof bytes);
}

int64_t RandomBootId() {
  InitSodium();
  uint64_t value = 0;
  while (value == 0) {
    randombytes_buf(&value, sizeof value);
    value >>= 1;
  }
  return static_cast<int64_t>(value);
}

}  // namespace rig::transport
