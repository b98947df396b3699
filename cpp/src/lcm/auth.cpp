#include "vfo/lcm/auth.hpp"

#include <sodium.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "vfo/lcm/clock.hpp"
#include "vfo/util/fnv1a.hpp"

namespace vfo {

namespace {

static_assert(sizeof(crypto_auth_hmacsha256_state) <= 512, "LcmAuthKey::state_ too small");
static_assert(crypto_auth_hmacsha256_BYTES == kAuthTagSize, "HMAC-SHA256 tag size");

void init_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium: initialisation failed");
}

void put_u64(std::uint8_t* p, std::uint64_t v) noexcept {
  for (int i = 7; i >= 0; --i, v >>= 8) p[i] = static_cast<std::uint8_t>(v & 0xffu);
}

std::uint64_t get_u64(const std::uint8_t* p) noexcept {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v;
}

std::uint64_t fnv1a(const char* s) noexcept {
  Fnv1a64 h;
  h.add(s, std::strlen(s));
  return h.value();
}

}  // namespace

LcmAuthKey::LcmAuthKey(const std::uint8_t* data, std::size_t size, const std::string& what) {
  if (data == nullptr || size < kMinAuthKeySize || size > kMaxAuthKeySize) {
    throw std::invalid_argument(what + ": a key must have " + std::to_string(kMinAuthKeySize) + " to " +
                                std::to_string(kMaxAuthKeySize) + " bytes, got " + std::to_string(size) +
                                " (make one with: head -c 32 /dev/urandom > key)");
  }
  init_sodium();
  auto* state = reinterpret_cast<crypto_auth_hmacsha256_state*>(state_);
  crypto_auth_hmacsha256_init(state, data, size);
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(digest, data, size);
  std::copy(digest, digest + id_.size(), id_.begin());
}

LcmAuthKey::~LcmAuthKey() { sodium_memzero(state_, sizeof state_); }

LcmAuthKey::LcmAuthKey(const LcmAuthKey& other) : id_(other.id_) {
  std::memcpy(state_, other.state_, sizeof state_);
}

LcmAuthKey& LcmAuthKey::operator=(const LcmAuthKey& other) {
  std::memcpy(state_, other.state_, sizeof state_);
  id_ = other.id_;
  return *this;
}

std::string LcmAuthKey::id_hex() const {
  char text[17];
  for (std::size_t i = 0; i < id_.size(); ++i) std::snprintf(text + 2 * i, 3, "%02x", id_[i]);
  return text;
}

void LcmAuthKey::tag(const char* channel, const std::uint8_t* data, std::size_t size,
                     std::uint8_t (&out)[kAuthTagSize]) const noexcept {
  crypto_auth_hmacsha256_state state;
  std::memcpy(&state, state_, sizeof state);
  const unsigned char separator = 0;
  crypto_auth_hmacsha256_update(&state, reinterpret_cast<const unsigned char*>(channel), std::strlen(channel));
  crypto_auth_hmacsha256_update(&state, &separator, 1);
  crypto_auth_hmacsha256_update(&state, data, size);
  crypto_auth_hmacsha256_final(&state, out);
  sodium_memzero(&state, sizeof state);
}

LcmAuthKey load_lcm_key(const std::string& path) {
  const std::string what = "key_file '" + path + "'";
  struct stat st {};
  if (path.empty()) throw std::invalid_argument("key_file: empty path");
  if (::stat(path.c_str(), &st) != 0) throw std::invalid_argument(what + ": no such file");
  if (!S_ISREG(st.st_mode)) throw std::invalid_argument(what + ": not a regular file");
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw std::invalid_argument(what + ": readable by group or others (mode " + mode +
                                "); a shared key authenticates nobody: chmod 600 it");
  }
  if (st.st_size > static_cast<off_t>(kMaxAuthKeySize)) {
    throw std::invalid_argument(what + ": a key must have " + std::to_string(kMinAuthKeySize) + " to " +
                                std::to_string(kMaxAuthKeySize) + " bytes, got " + std::to_string(st.st_size));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(what + ": cannot read it");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::invalid_argument(what + ": cannot read it");
  LcmAuthKey key(bytes.data(), bytes.size(), what);
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

int lcm_url_ttl(const std::string& url) noexcept {
  const std::size_t query = url.find('?');
  if (query == std::string::npos) return 0;
  for (std::size_t at = query + 1; at < url.size();) {
    const std::size_t end = std::min(url.find('&', at), url.size());
    if (url.compare(at, 4, "ttl=") == 0) {
      if (end == at + 4 || end - at > 4 + 3) return -1;
      int ttl = 0;
      for (std::size_t i = at + 4; i < end; ++i) {
        if (url[i] < '0' || url[i] > '9') return -1;
        ttl = 10 * ttl + (url[i] - '0');
      }
      return ttl;
    }
    at = end + 1;
  }
  return 0;
}

void require_key_off_host(const std::string& url, const std::string& key_file, bool insecure) {
  const int ttl = lcm_url_ttl(url);
  if (ttl == 0 || !key_file.empty() || insecure) return;
  throw std::invalid_argument(
      "url '" + url + "' has " + (ttl < 0 ? std::string("an unreadable ttl") : "ttl=" + std::to_string(ttl)) +
      ": its traffic leaves the host, so it must be authenticated: give --key-file (or [lcm] key_file), "
      "or --insecure to run unauthenticated anyway");
}

LcmSigner::LcmSigner(const LcmAuthKey& key, std::uint64_t sender_id) : key_(key), sender_id_(sender_id) {
  init_sodium();
  while (sender_id_ == 0) randombytes_buf(&sender_id_, sizeof sender_id_);
}

int LcmSigner::seal(const char* channel, std::uint8_t* buffer, int payload_size, int capacity) noexcept {
  if (buffer == nullptr || payload_size < 0 || capacity < kAuthOverhead ||
      payload_size > capacity - kAuthOverhead) {
    return -1;
  }
  const std::int64_t now = realtime_utime();
  counter_ = std::max(counter_ + 1, now > 0 ? static_cast<std::uint64_t>(now) : 0u);
  std::copy(kAuthMagic.begin(), kAuthMagic.end(), buffer);
  std::copy(key_.id().begin(), key_.id().end(), buffer + 8);
  put_u64(buffer + 16, sender_id_);
  put_u64(buffer + 24, counter_);
  const std::size_t signed_size = static_cast<std::size_t>(kAuthHeaderSize + payload_size);
  std::uint8_t tag[kAuthTagSize];
  key_.tag(channel, buffer, signed_size, tag);
  std::memcpy(buffer + signed_size, tag, kAuthTagSize);
  return payload_size + kAuthOverhead;
}

LcmVerifier::LcmVerifier(const LcmAuthKey& key) : key_(key) {}

AuthResult LcmVerifier::count(AuthResult result) noexcept {
  switch (result) {
    case AuthResult::kOk: ++counters_.accepted; break;
    case AuthResult::kUnauthenticated: ++counters_.unauthenticated; break;
    case AuthResult::kTruncated: ++counters_.truncated; break;
    case AuthResult::kWrongKey: ++counters_.wrong_key; break;
    case AuthResult::kBadTag: ++counters_.bad_tag; break;
    case AuthResult::kReplayed: ++counters_.replayed; break;
  }
  return result;
}

AuthResult LcmVerifier::verify(const char* channel, const void* data, int size, std::uint64_t now_us,
                               const std::uint8_t*& payload, int& payload_size) noexcept {
  ++calls_;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  if (bytes == nullptr || size <= 0) return count(AuthResult::kUnauthenticated);
  const std::size_t n = static_cast<std::size_t>(size);
  const std::size_t head = std::min(n, kAuthMagic.size());
  if (!std::equal(bytes, bytes + head, kAuthMagic.begin())) return count(AuthResult::kUnauthenticated);
  if (size < kAuthOverhead) return count(AuthResult::kTruncated);
  if (!std::equal(key_.id().begin(), key_.id().end(), bytes + 8)) return count(AuthResult::kWrongKey);
  const std::size_t signed_size = n - kAuthTagSize;
  std::uint8_t tag[kAuthTagSize];
  key_.tag(channel, bytes, signed_size, tag);
  if (sodium_memcmp(tag, bytes + signed_size, kAuthTagSize) != 0) return count(AuthResult::kBadTag);

  const std::uint64_t channel_hash = fnv1a(channel);
  const std::uint64_t sender_id = get_u64(bytes + 16);
  const std::uint64_t counter = get_u64(bytes + 24);
  if (now_us != 0) {  // differences only, so no overflow for any counter
    const std::uint64_t distance = counter > now_us ? counter - now_us : now_us - counter;
    if (distance > kAuthMaxAgeUs) return count(AuthResult::kReplayed);
  }
  Sender* slot = nullptr;
  Sender* oldest = &senders_[0];
  for (Sender& s : senders_) {
    if (s.last_use != 0 && s.channel_hash == channel_hash && s.sender_id == sender_id) {
      slot = &s;
      break;
    }
    if (s.last_use < oldest->last_use) oldest = &s;
  }
  if (slot != nullptr && counter <= slot->counter) return count(AuthResult::kReplayed);
  if (slot == nullptr) {
    slot = oldest;
    slot->channel_hash = channel_hash;
    slot->sender_id = sender_id;
  }
  slot->counter = counter;
  slot->last_use = calls_;
  payload = bytes + kAuthHeaderSize;
  payload_size = size - kAuthOverhead;
  return count(AuthResult::kOk);
}

AuthResult verify_message(LcmVerifier* verifier, const char* channel, const void*& data,
                          int& size) noexcept {
  if (verifier == nullptr) return AuthResult::kOk;
  const std::uint8_t* payload = nullptr;
  int payload_size = 0;
  const AuthResult r = verifier->verify(channel, data, size, static_cast<std::uint64_t>(realtime_utime()),
                                        payload, payload_size);
  if (r != AuthResult::kOk) return r;
  data = payload;
  size = payload_size;
  return r;
}

bool verify_and_unwrap(LcmVerifier* verifier, const char* channel, const void*& data,
                       int& size) noexcept {
  return verify_message(verifier, channel, data, size) == AuthResult::kOk;
}

}  // namespace vfo
