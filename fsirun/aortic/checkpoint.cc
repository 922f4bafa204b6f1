#include "fsirun/aortic/checkpoint.h"

#include <openssl/evp.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace hv::fsi::aortic {

static_assert(std::endian::native == std::endian::little,
              "checkpoint files are little endian; add byte swapping for this host");

namespace {

constexpr char kMagic[8] = {'H', 'V', 'C', 'K', 'P', 'T', '\r', '\n'};
constexpr size_t kShaBytes = 32;

// Incremental SHA-256 (OpenSSL EVP).
class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new()) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_, EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("checkpoint: SHA-256 init failed");
  }
  ~Sha256() { EVP_MD_CTX_free(ctx_); }
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* p, size_t n) {
    if (EVP_DigestUpdate(ctx_, p, n) != 1) throw std::runtime_error("checkpoint: SHA-256 failed");
  }
  std::string final() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    if (EVP_DigestFinal_ex(ctx_, md, &len) != 1 || len != kShaBytes)
      throw std::runtime_error("checkpoint: SHA-256 final failed");
    return std::string(reinterpret_cast<char*>(md), len);
  }

 private:
  EVP_MD_CTX* ctx_;
};

// Writes bytes to the stream and the digest together.
struct HashingWriter {
  std::ostream& os;
  Sha256& sha;
  void bytes(const void* p, size_t n) {
    os.write(static_cast<const char*>(p), std::streamsize(n));
    sha.update(p, n);
  }
  template <class T>
  void pod(T v) {
    bytes(&v, sizeof v);
  }
};

// Bounds-checked reader over the file image; every failure names the file.
struct Reader {
  const std::string& buf;
  size_t end;  // excludes the checksum
  const std::string& file;
  size_t pos = 0;
  void need(size_t n) const {
    if (end - pos < n)
      throw InputError(file + ": checkpoint is truncated or damaged (entry runs past the end)");
  }
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  std::string bytes(size_t n) {
    need(n);
    std::string s = buf.substr(pos, n);
    pos += n;
    return s;
  }
};

}  // namespace

void Checkpoint::put_bytes(const std::string& name, std::string bytes) {
  entries_[name] = Entry{Type::kBytes, std::move(bytes)};
}
void Checkpoint::put_doubles(const std::string& name, const std::vector<double>& v) {
  entries_[name] = Entry{Type::kDoubles, std::string(reinterpret_cast<const char*>(v.data()),
                                                     v.size() * sizeof(double))};
}
void Checkpoint::put_string(const std::string& name, const std::string& s) {
  entries_[name] = Entry{Type::kString, s};
}
void Checkpoint::put_int(const std::string& name, int64_t v) {
  entries_[name] = Entry{Type::kInt, std::string(reinterpret_cast<const char*>(&v), sizeof v)};
}
void Checkpoint::put_double(const std::string& name, double v) {
  entries_[name] = Entry{Type::kDouble, std::string(reinterpret_cast<const char*>(&v), sizeof v)};
}

std::vector<std::string> Checkpoint::names() const {
  std::vector<std::string> n;
  for (const auto& [k, e] : entries_) n.push_back(k);
  return n;
}

const Checkpoint::Entry& Checkpoint::entry(const std::string& name, Type t) const {
  auto it = entries_.find(name);
  const std::string label = source_.empty() ? "checkpoint" : source_;
  if (it == entries_.end()) throw InputError(label + ": checkpoint has no entry '" + name + "'");
  if (it->second.type != t)
    throw InputError(label + ": checkpoint entry '" + name + "' has another type");
  return it->second;
}

const std::string& Checkpoint::get_bytes(const std::string& name) const {
  return entry(name, Type::kBytes).data;
}
std::vector<double> Checkpoint::get_doubles(const std::string& name) const {
  const auto& d = entry(name, Type::kDoubles).data;
  std::vector<double> v(d.size() / sizeof(double));
  std::memcpy(v.data(), d.data(), v.size() * sizeof(double));
  return v;
}
void Checkpoint::get_doubles_into(const std::string& name, double* out, size_t n) const {
  const auto& d = entry(name, Type::kDoubles).data;
  if (d.size() != n * sizeof(double))
    throw InputError((source_.empty() ? "checkpoint" : source_) + ": checkpoint entry '" + name +
                     "' holds " + std::to_string(d.size() / sizeof(double)) + " values, expected " +
                     std::to_string(n));
  std::memcpy(out, d.data(), d.size());
}
std::string Checkpoint::get_string(const std::string& name) const {
  return entry(name, Type::kString).data;
}
int64_t Checkpoint::get_int(const std::string& name) const {
  int64_t v;
  std::memcpy(&v, entry(name, Type::kInt).data.data(), sizeof v);
  return v;
}
double Checkpoint::get_double(const std::string& name) const {
  double v;
  std::memcpy(&v, entry(name, Type::kDouble).data.data(), sizeof v);
  return v;
}

void Checkpoint::write(const std::string& path) const {
  AtomicFile f(path);
  Sha256 sha;
  HashingWriter w{f.stream(), sha};
  w.bytes(kMagic, sizeof kMagic);
  w.pod<uint32_t>(kCheckpointFormatVersion);
  w.pod<uint32_t>(uint32_t(entries_.size()));
  for (const auto& [name, e] : entries_) {
    w.pod<uint32_t>(uint32_t(name.size()));
    w.bytes(name.data(), name.size());
    w.pod<uint8_t>(uint8_t(e.type));
    w.pod<uint64_t>(uint64_t(e.data.size()));
    w.bytes(e.data.data(), e.data.size());
  }
  const std::string digest = sha.final();
  f.stream().write(digest.data(), std::streamsize(digest.size()));
  if (!f.stream()) throw std::runtime_error("cannot write checkpoint " + path);
  f.commit();
}

Checkpoint Checkpoint::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open checkpoint");
  std::string buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t header = sizeof kMagic + 2 * sizeof(uint32_t);
  if (buf.size() < sizeof kMagic || std::memcmp(buf.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(path + ": not a checkpoint file (wrong magic)");
  if (buf.size() < header + kShaBytes)
    throw InputError(path + ": checkpoint is truncated (" + std::to_string(buf.size()) + " bytes)");
  uint32_t version;
  std::memcpy(&version, buf.data() + sizeof kMagic, sizeof version);
  if (version != kCheckpointFormatVersion)
    throw InputError(path + ": checkpoint format version " + std::to_string(version) +
                     ", this program reads version " + std::to_string(kCheckpointFormatVersion));
  const size_t body = buf.size() - kShaBytes;
  Sha256 sha;
  sha.update(buf.data(), body);
  if (sha.final() != buf.substr(body))
    throw InputError(path + ": checkpoint checksum mismatch (truncated or corrupted file)");

  Checkpoint c;
  c.source_ = path;
  Reader r{buf, body, path};
  r.pos = header;
  uint32_t count;
  std::memcpy(&count, buf.data() + sizeof kMagic + sizeof(uint32_t), sizeof count);
  for (uint32_t i = 0; i < count; ++i) {
    const auto name_len = r.pod<uint32_t>();
    std::string name = r.bytes(name_len);
    const auto type = r.pod<uint8_t>();
    if (type < 1 || type > 5)
      throw InputError(path + ": checkpoint entry '" + name + "' has an unknown type");
    const auto len = r.pod<uint64_t>();
    if ((type == uint8_t(Type::kInt) || type == uint8_t(Type::kDouble)) && len != 8)
      throw InputError(path + ": checkpoint entry '" + name + "' has a bad length");
    c.entries_[name] = Entry{Type(type), r.bytes(len)};
  }
  if (r.pos != body) throw InputError(path + ": checkpoint has trailing bytes after its entries");
  return c;
}

std::string checkpoint_path(const std::string& dir, int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%09lld.hvc", static_cast<long long>(step));
  return (std::filesystem::path(dir) / name).string();
}

namespace {
const std::regex& checkpoint_name() {
  static const std::regex pattern("checkpoint_([0-9]+)\\.hvc");
  return pattern;
}
}  // namespace

int prepare_checkpoint_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  static const std::regex temporary("checkpoint_[0-9]+\\.hvc\\.tmp\\.[0-9]+");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  int removed = 0;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, checkpoint_name()) && !e.is_regular_file())
      throw OutputError(e.path().string() +
                        " is not a file: the run could not write its checkpoint there");
    if (std::regex_match(name, temporary) && e.is_regular_file() && fs::remove(e.path(), ec))
      ++removed;
  }
  return removed;
}

void keep_newest_checkpoints(const std::string& dir, long keep) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::pair<long long, fs::path>> found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && std::regex_match(name, m, checkpoint_name()))
      found.emplace_back(std::stoll(m[1].str()), e.path());
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t k = size_t(std::max(0L, keep)); k < found.size(); ++k)
    fs::remove(found[k].second, ec);
}

std::optional<std::string> latest_checkpoint(const std::string& dir,
                                             std::vector<std::string>* skipped) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  std::vector<std::pair<long long, std::string>> found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (!std::regex_match(name, m, checkpoint_name())) continue;
    if (e.is_regular_file())
      found.emplace_back(std::stoll(m[1].str()), e.path().string());
    else if (skipped)
      skipped->push_back(e.path().string() + ": not a file");
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [step, path] : found) {
    try {
      Checkpoint::read(path);
      return path;
    } catch (const InputError& err) {
      if (skipped) skipped->push_back(err.what());
    }
  }
  return std::nullopt;
}

}  // namespace hv::fsi::aortic
