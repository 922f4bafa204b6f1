// Checkpoint container: a versioned, checksummed binary file of named blobs.
//
// Layout (little endian):
//   magic   8 bytes "HVCKPT\r\n"   (the \r\n catches text-mode mangling)
//   version uint32                 (kCheckpointFormatVersion)
//   count   uint32                 number of entries
//   entries count x { uint32 name_len, name bytes, uint8 type, uint64 len, len bytes }
//   sha256  32 bytes over every byte before it
// Written through hv::AtomicFile (temp name, fsync, rename), so a crash leaves the previous
// file or none. Reading refuses a wrong magic, another version, a truncated file, a
// checksum mismatch, or a missing/mistyped entry, with an hv::InputError naming the file.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hv::fsi::aortic {

inline constexpr uint32_t kCheckpointFormatVersion = 1;

class Checkpoint {
 public:
  enum class Type : uint8_t { kBytes = 1, kDoubles = 2, kString = 3, kInt = 4, kDouble = 5 };

  void put_bytes(const std::string& name, std::string bytes);
  void put_doubles(const std::string& name, const std::vector<double>& v);
  void put_string(const std::string& name, const std::string& s);
  void put_int(const std::string& name, int64_t v);
  void put_double(const std::string& name, double v);

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  std::vector<std::string> names() const;
  const std::string& get_bytes(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name) const;
  // Copies into a caller-sized array; the stored length must equal n.
  void get_doubles_into(const std::string& name, double* out, size_t n) const;
  std::string get_string(const std::string& name) const;
  int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;

  // Atomic write (throws std::runtime_error on I/O failure).
  void write(const std::string& path) const;
  // Reads and validates everything (throws hv::InputError naming the file).
  static Checkpoint read(const std::string& path);
  // The file label used in messages (the path it was read from; empty if built in memory).
  const std::string& source() const { return source_; }

 private:
  struct Entry {
    Type type;
    std::string data;
  };
  const Entry& entry(const std::string& name, Type t) const;
  std::map<std::string, Entry> entries_;
  std::string source_;
};

// <dir>/checkpoint_<step, 9 digits>.hvc
std::string checkpoint_path(const std::string& dir, int64_t step);
// The valid checkpoint with the highest step in dir (files named as checkpoint_path; temp
// files and damaged ones are skipped, each damaged one reported through `skipped`).
std::optional<std::string> latest_checkpoint(const std::string& dir,
                                             std::vector<std::string>* skipped = nullptr);

// Housekeeping of a run's checkpoint folder, which has one writer (the run folder's lock):
// - prepare_checkpoint_folder at the start of a run removes the temporary files a killed
//   writer left (checkpoint_*.hvc.tmp.<pid>) and refuses, with an hv::OutputError, an entry
//   named like a checkpoint that is not a file (the run could not write its checkpoint there);
//   returns how many temporaries it removed.
// - keep_newest_checkpoints after each write keeps the `keep` checkpoints of highest step in
//   the folder, those of earlier legs of a resumed run included, and removes the others.
int prepare_checkpoint_folder(const std::string& dir);
void keep_newest_checkpoints(const std::string& dir, long keep);

}  // namespace hv::fsi::aortic
