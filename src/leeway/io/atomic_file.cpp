#include "leeway/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::io {

namespace {

std::string temporary_name(const std::string& path) {
  const std::filesystem::path p(path);
  std::string name = ".";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "." + string
  name.append(p.filename().string()).append(".").append(std::to_string(::getpid())).append(".tmp");
  return p.has_parent_path() ? (p.parent_path() / name).string() : name;
}

std::string why(int err) { return std::strerror(err); }

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(temporary_name(path_)) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw core::OutputError(fmt::format("{}: cannot be written ({})", path_, why(errno)));
}

AtomicFile::~AtomicFile() {
  if (published_) return;
  if (out_.is_open()) out_.close();
  std::remove(tmp_.c_str());
}

void AtomicFile::finish() {
  if (finished_) return;
  out_.flush();
  const bool written = static_cast<bool>(out_);
  const int err = errno;
  out_.close();  // sets failbit when the last flush or the close fails
  if (!written || !out_)
    throw core::OutputError(fmt::format("{}: write failed ({})", path_, why(written ? errno : err)));
  // A closed file's data may still sit in the page cache: have it written out, and report a
  // device that refuses it.
  const int fd = ::open(tmp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw core::OutputError(fmt::format("{}: write failed ({})", path_, why(errno)));
  const int rc = ::fsync(fd);
  const int fsync_err = errno;
  ::close(fd);
  if (rc != 0 && fsync_err != EINVAL && fsync_err != EROFS)  // EINVAL: a file that cannot be synced
    throw core::OutputError(fmt::format("{}: write failed ({})", path_, why(fsync_err)));
  finished_ = true;
}

void AtomicFile::publish() {
  finish();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw core::OutputError(fmt::format("{}: cannot be written ({})", path_, why(errno)));
  published_ = true;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  f.publish();
}

FolderLock::FolderLock(const std::string& dir) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw core::OutputError(fmt::format("{}: cannot be opened as a folder ({})", dir, why(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    // A file system without flock (some network mounts): the folder is written unguarded, as
    // before, rather than refused.
    if (err == ENOLCK || err == EOPNOTSUPP || err == ENOTSUP) return;
    if (err == EWOULDBLOCK)
      throw core::OutputError(fmt::format(
          "{}: another leeway run is writing to this folder; wait for it or choose another --out", dir));
    throw core::OutputError(fmt::format("{}: cannot be locked ({})", dir, why(err)));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

void remove_stale_temporaries(const std::string& dir, const std::string& name) {
  std::error_code ec;
  std::string prefix = ".";
  prefix.append(name).append(".");
  const std::string suffix = ".tmp";
  const std::string own = temporary_name(name);
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f == own) continue;  // this process's own, about to be truncated anyway
    if (f.size() > prefix.size() + suffix.size() && f.starts_with(prefix) && f.ends_with(suffix))
      std::filesystem::remove(e.path(), ec);
  }
}

}  // namespace leeway::io
