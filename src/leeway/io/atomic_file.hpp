#pragma once
// Output files that are either absent, the previous complete version, or the new complete
// version: written under a temporary name in the same folder, every write, flush and close
// checked, then renamed into place. And the lock that keeps two runs out of one output folder.

#include <fstream>
#include <string>

namespace leeway::io {

// A file written to a hidden temporary name beside `path` (".NAME.PID.tmp"), renamed onto
// `path` by publish(). Destroyed before publish(), it removes the temporary: nothing of it
// remains under `path`. Every failure throws core::OutputError naming `path`.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes and closes the temporary and checks that every byte reached it (a full disk, a short
  // write), then asks the system to keep it (fsync). Idempotent.
  void finish();
  // finish(), then renames the temporary onto `path` (atomic within a folder).
  void publish();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return tmp_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool finished_ = false, published_ = false;
};

// Writes `text` to `path` through an AtomicFile.
void write_file_atomically(const std::string& path, const std::string& text);

// An exclusive advisory lock (flock) on an output folder, held for the object's life and
// released by the system when the process ends however it ends. Throws core::OutputError when
// another process holds it ("another leeway run is writing to DIR"); on a file system without
// flock it holds nothing.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Removes the temporaries that killed writers left in `dir` for the file `name`
// (".NAME.*.tmp"). Call it with the folder locked.
void remove_stale_temporaries(const std::string& dir, const std::string& name);

}  // namespace leeway::io
