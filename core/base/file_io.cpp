#include "core/base/file_io.hpp"

#include <signal.h>

#include <csignal>

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <streambuf>

namespace smarm {
namespace {

std::string reason(int err) { return std::strerror(err); }

std::string size_text(std::size_t bytes) {
  if (bytes >= (1ull << 30)) return std::to_string(bytes >> 30) + " GiB";
  return std::to_string(bytes >> 20) + " MiB";
}

// Opens `path` for reading and checks it is a regular file of at most max_bytes. The checks
// are made on the opened descriptor, so the file cannot be swapped between check and read.
int open_regular(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string where = path.string();
  if (where.empty()) throw FileError("an empty file name");
  // O_NONBLOCK: opening a FIFO for reading must not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw FileError(where + ": cannot open the file (" + reason(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw FileError(where + ": cannot read the file (" + reason(err) + ")");
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw FileError(where + ": is a folder, not a file");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw FileError(where + ": is not a regular file (a device, pipe or socket)");
  }
  if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw FileError(where + ": is larger than " + size_text(max_bytes) + ", the most read");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

// A read-only stream over a descriptor that stops (with an error) past max_bytes, in case
// the file grows while it is read.
class BoundedInputBuffer : public std::streambuf {
 public:
  BoundedInputBuffer(int fd, std::size_t max_bytes) : fd_(fd), left_(max_bytes) {}
  ~BoundedInputBuffer() override { ::close(fd_); }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    if (left_ == 0) return traits_type::eof();
    ssize_t n = 0;
    do {
      n = ::read(fd_, buf_.data(), std::min(buf_.size(), left_));
    } while (n < 0 && errno == EINTR);
    if (n <= 0) return traits_type::eof();
    left_ -= static_cast<std::size_t>(n);
    setg(buf_.data(), buf_.data(), buf_.data() + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  int fd_;
  std::size_t left_;
  std::array<char, 1 << 16> buf_{};
};

class BoundedInputStream : public std::istream {
 public:
  BoundedInputStream(int fd, std::size_t max_bytes) : std::istream(nullptr), buf_(fd, max_bytes) {
    rdbuf(&buf_);
  }

 private:
  BoundedInputBuffer buf_;
};

// Temporary files open now, for a signal handler to remove. Fixed slots of plain chars: a
// handler may only read memory and call unlink().
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a path
  char path[kPathMax] = {};
};
// Zero-initialised at load time (no constructor touching its 256 KiB at start-up).
constinit std::array<Slot, kSlots> g_temporaries{};

int register_temporary(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_temporaries[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_temporaries[i].path, path.c_str(), path.size() + 1);
      g_temporaries[i].state.store(2);
      return i;
    }
  }
  return -1;  // more than kSlots at once: only a signal would leave this one behind
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_temporaries[slot].state.store(0);
}

// Follows links to the file they name (a dangling link names the file to create there).
std::filesystem::path resolve_links(const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(target, ec);
  if (ec) return target;
  for (int hops = 0; hops < 40 && std::filesystem::is_symlink(p, ec); ++hops) {
    const std::filesystem::path dest = std::filesystem::read_symlink(p, ec);
    if (ec) break;
    p = dest.is_absolute() ? dest : p.parent_path() / dest;
  }
  return p.lexically_normal();
}

// The seed from getrandom(2) (glibc 2.25), not std::random_device, whose libstdc++ calls
// arc4random (glibc 2.36): the FMU's binary links this file in, and the older glibc it then
// needs lets it load on Ubuntu 22.04 (docs/fmu.md, "The binary"). O_EXCL below makes a clash
// of names harmless, so a clock seed where getrandom fails is enough.
std::uint64_t temporary_name_seed() {
  std::uint64_t seed = 0;
  if (::getrandom(&seed, sizeof seed, GRND_NONBLOCK) != static_cast<ssize_t>(sizeof seed)) {
    seed = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  }
  return seed ^ (static_cast<std::uint64_t>(::getpid()) << 32);
}

std::string random_suffix() {
  thread_local std::mt19937_64 rng{temporary_name_seed()};
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

}  // namespace

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const int fd = open_regular(path, max_bytes);
  std::string text;
  std::array<char, 1 << 16> buf{};
  while (true) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw FileError(path.string() + ": cannot read the file (" + reason(err) + ")");
    }
    if (n == 0) break;
    text.append(buf.data(), static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      throw FileError(path.string() + ": is larger than " + size_text(max_bytes) +
                      ", the most read");
    }
  }
  ::close(fd);
  return text;
}

std::unique_ptr<std::istream> open_input(const std::filesystem::path& path, std::size_t max_bytes) {
  return std::make_unique<BoundedInputStream>(open_regular(path, max_bytes), max_bytes);
}

std::filesystem::path scenario_sidecar_path(const std::filesystem::path& csv_path) {
  std::filesystem::path p = csv_path;
  p.replace_extension(".scenario.json");
  return p;
}

// An output buffer over a descriptor that remembers the first write error.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd) { setp(buf_.data(), buf_.data() + buf_.size()); }
  int error() const { return error_; }

  bool flush_all() {
    const char* p = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        break;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(buf_.data(), buf_.data() + buf_.size());
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!flush_all()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_all() ? 0 : -1; }

 private:
  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buf_{};
};

AtomicFile::AtomicFile(const std::filesystem::path& target) : target_(target) {
  const std::string where = target_.string();
  if (where.empty()) throw FileError("an empty file name (give a path, or - for standard output)");
  if (where == "-") {
    standard_output_ = direct_ = true;
    std::cout.flush();
    fd_ = STDOUT_FILENO;
    temp_ = target_;
  } else {
    final_ = resolve_links(target_);
    struct stat st {};
    const bool exists = ::stat(final_.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) throw FileError(where + ": is a folder, not a file");
    if (exists && !S_ISREG(st.st_mode)) {
      // A device or a pipe (/dev/null, /dev/stdout, a FIFO) cannot be replaced: write it.
      direct_ = true;
      temp_ = target_;
      fd_ = ::open(final_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      if (fd_ < 0) throw FileError(where + ": cannot write here (" + reason(errno) + ")");
    } else {
      const std::filesystem::path folder = final_.parent_path();
      struct stat dir {};
      if (::stat(folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)) {
        throw FileError(where + ": no folder " + folder.string());
      }
      // The new file gets the old one's permission bits (and owner, where we may), or the
      // usual 0666 less the umask.
      const mode_t mode = exists ? (st.st_mode & 07777) : 0666;
      // Hidden, and named after the target: as much of its name as leaves room for the 22
      // characters added within a folder entry's 255 bytes (a name of 234 or more failed).
      constexpr std::size_t kMaxEntry = 255;
      constexpr std::size_t kAdded = 22;  // ".", ".", 16 hexadecimal digits, ".tmp"
      const std::string base = final_.filename().string().substr(0, kMaxEntry - kAdded);
      for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
        std::string name = ".";
        name.append(base).append(".").append(random_suffix());
        name.append(".tmp");
        temp_ = folder / name;
        // O_EXCL: never an existing file, and never through a link planted at that name.
        fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
        if (fd_ < 0 && errno != EEXIST) {
          throw FileError(where + ": cannot write here (" + reason(errno) + ")");
        }
      }
      if (fd_ < 0) throw FileError(where + ": cannot create a temporary file beside it");
      registry_slot_ = register_temporary(temp_.string());
      if (exists) {
        ::fchmod(fd_, mode);
        if (::geteuid() == 0) (void)!::fchown(fd_, st.st_uid, st.st_gid);
      }
    }
  }
  buffer_ = std::make_unique<Buffer>(fd_);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() { discard(); }

std::ostream& AtomicFile::stream() { return *stream_; }

void AtomicFile::discard() {
  if (done_) return;
  done_ = true;
  if (direct_) {
    buffer_->flush_all();
    if (!standard_output_) ::close(fd_);
    return;
  }
  ::close(fd_);
  ::unlink(temp_.c_str());
  unregister_temporary(registry_slot_);
}

void AtomicFile::commit() {
  if (done_) throw FileError(target_.string() + ": already written");
  const std::string where = target_.string() == "-" ? "standard output" : target_.string();
  auto fail = [&](int err) {
    discard();
    throw FileError(where + ": writing failed (" + reason(err) + ")");
  };
  stream_->flush();
  if (!buffer_->flush_all() || buffer_->error()) fail(buffer_->error() ? buffer_->error() : EIO);
  if (!*stream_) fail(EIO);
  if (direct_) {
    done_ = true;
    if (!standard_output_ && ::close(fd_) != 0) {
      throw FileError(where + ": writing failed (" + reason(errno) + ")");
    }
    return;
  }
  // A full disk or a failing device may only show at fsync() or close().
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    done_ = true;
    ::unlink(temp_.c_str());
    unregister_temporary(registry_slot_);
    throw FileError(where + ": writing failed (" + reason(err) + ")");
  }
  done_ = true;
  if (::rename(temp_.c_str(), final_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    unregister_temporary(registry_slot_);
    throw FileError(where + ": cannot replace the file (" + reason(err) + ")");
  }
  unregister_temporary(registry_slot_);
}

void remove_temporaries_now() noexcept {
  for (auto& slot : g_temporaries) {
    if (slot.state.load() == 2) ::unlink(slot.path);
  }
}

void check_standard_output() {
  errno = 0;
  std::cout.flush();  // with the default sync_with_stdio, this is fflush(stdout)
  int err = errno;
  const bool cout_ok = static_cast<bool>(std::cout);
  errno = 0;
  const bool stdio_ok = std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (err == 0) err = errno;
  if (!cout_ok || !stdio_ok) {
    throw FileError("standard output: writing failed (" + reason(err ? err : EIO) + ")");
  }
}

namespace {
extern "C" void die_after_removing_temporaries(int sig) {
  remove_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

void remove_temporaries_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
    struct sigaction old {};
    // A signal the caller ignores stays ignored: `nohup` keeps a recording going when the
    // terminal closes, and a background job of a script is not stopped by Ctrl-C.
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = die_after_removing_temporaries;
    sigemptyset(&action.sa_mask);
    sigaction(sig, &action, nullptr);
  }
}

}  // namespace smarm
