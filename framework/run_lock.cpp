#include "framework/run_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "framework/errors.hpp"

namespace tidesurf {

namespace {

std::string read_all(int fd) {
  std::string text;
  char buf[256];
  if (::lseek(fd, 0, SEEK_SET) < 0) return text;
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  return text;
}

long pid_in(const std::string& text) {
  // "pid 12345 ..." as written below.
  if (text.rfind("pid ", 0) != 0) return 0;
  return std::strtol(text.c_str() + 4, nullptr, 10);
}

bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

RunFolderLock::RunFolderLock(const std::string& dir, std::string* note) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = dir + "/.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RunError("cannot create the run folder's lock " + path + ": " + std::strerror(errno) +
                   " (is the output folder writable?)");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    int err = errno;
    std::string holder = read_all(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw RunError("cannot lock the run folder " + dir + ": " + std::strerror(err));
    long pid = pid_in(holder);
    throw RunError("the run folder " + dir + " is in use by another tidesurf run (" +
                   (pid > 0 ? "process " + std::to_string(pid) : std::string("process unknown")) +
                   "); wait for it to finish, or give this run another --out");
  }
  long previous = pid_in(read_all(fd_));
  if (previous > 0 && previous != ::getpid() && note)
    *note = "the run folder " + dir + " was locked by process " + std::to_string(previous) + ", which " +
            (alive(previous) ? "no longer holds it" : "is no longer running") +
            " (a killed run?); its files are overwritten or resumed as usual";
  std::string mine = "pid " + std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, mine.data(), mine.size(), 0) != static_cast<ssize_t>(mine.size())) {
    // The lock itself holds; only the name in the message of a second run would be missing.
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ < 0) return;
  // Emptied, not removed: a waiting run may already have the file open.
  if (::ftruncate(fd_, 0) != 0) {
  }
  ::close(fd_);
}

CacheEntryLock::CacheEntryLock(const std::string& lock_path, const std::function<void()>& on_wait) {
  fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RunError("cannot create the cache lock " + lock_path + ": " + std::strerror(errno) +
                   " (is the cache folder writable?)");
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  if (errno != EWOULDBLOCK) {
    int err = errno;
    ::close(fd_);
    throw RunError("cannot lock " + lock_path + ": " + std::strerror(err));
  }
  if (on_wait) on_wait();
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    int err = errno;
    ::close(fd_);
    throw RunError("cannot lock " + lock_path + ": " + std::strerror(err));
  }
}

CacheEntryLock::~CacheEntryLock() {
  if (fd_ >= 0) ::close(fd_);  // the file stays: a waiter may hold it open
}

}  // namespace tidesurf
