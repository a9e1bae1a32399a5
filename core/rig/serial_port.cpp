#include "core/rig/serial_port.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include "core/rig/rig_protocol.hpp"

namespace smarm {
namespace {

[[noreturn]] void fail(const std::string& device, const std::string& what, int err) {
  throw SerialError(device + ": " + what + " (" + std::strerror(err) + ")");
}

/// 115200 8N1 raw: no echo, no canonical mode, no signals, no flow control, no CR/NL mapping.
void make_raw(int fd, const std::string& device) {
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) fail(device, "is not a serial port", errno);
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  // VMIN 1 with O_NONBLOCK: a read with nothing waiting is EAGAIN, not a 0 that looks like an
  // end of file.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, B115200) != 0 || cfsetospeed(&tio, B115200) != 0 ||
      tcsetattr(fd, TCSANOW, &tio) != 0) {
    fail(device, "cannot set 115200 8N1", errno);
  }
}

}  // namespace

SerialPort::SerialPort(int fd, std::string name, int held_fd)
    : fd_(fd), held_fd_(held_fd), name_(std::move(name)) {}

SerialPort SerialPort::open(const std::string& device) {
  if (device.empty()) throw SerialError("the port's name is empty");
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail(device, "cannot open", errno);
  SerialPort port(fd, device);
  make_raw(fd, device);
  tcflush(fd, TCIFLUSH);  // what an earlier session left unread
  return port;
}

SerialPort SerialPort::open_pty(std::string& slave_path) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master < 0) fail("pty", "cannot open a pseudo-terminal", errno);
  SerialPort port(master, "pty");
  if (grantpt(master) != 0 || unlockpt(master) != 0) fail("pty", "cannot unlock", errno);
  char name[128];
  if (ptsname_r(master, name, sizeof name) != 0) fail("pty", "has no slave", errno);
  // The slave raw before anyone opens it: a canonical slave would echo the master's lines
  // back to it. Held open so that the master does not hang up when a client closes it.
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave < 0) fail(name, "cannot open", errno);
  port.held_fd_ = slave;
  make_raw(slave, name);
  port.name_ = std::string("pty master of ") + name;
  slave_path = name;
  return port;
}

SerialPort::SerialPort(SerialPort&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      held_fd_(std::exchange(o.held_fd_, -1)),
      name_(std::move(o.name_)),
      partial_(std::move(o.partial_)),
      discarding_(o.discarding_),
      overlong_(o.overlong_) {}

SerialPort& SerialPort::operator=(SerialPort&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = std::exchange(o.fd_, -1);
    held_fd_ = std::exchange(o.held_fd_, -1);
    name_ = std::move(o.name_);
    partial_ = std::move(o.partial_);
    discarding_ = o.discarding_;
    overlong_ = o.overlong_;
  }
  return *this;
}

SerialPort::~SerialPort() { close(); }

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  if (held_fd_ >= 0) ::close(held_fd_);
  fd_ = held_fd_ = -1;
}

void SerialPort::write_line(std::string_view line, std::chrono::milliseconds timeout) {
  if (fd_ < 0) throw SerialError(name_ + ": is closed");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!line.empty()) {
    const ssize_t n = ::write(fd_, line.data(), line.size());
    if (n > 0) {
      line.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) fail(name_, "cannot write", errno);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw SerialError(name_ + ": cannot write (the line stays full)");
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) < 0 && errno != EINTR) {
      fail(name_, "cannot wait to write", errno);
    }
    if (p.revents & (POLLHUP | POLLERR)) throw SerialError(name_ + ": hung up");
  }
}

bool SerialPort::try_write_line(std::string_view line) {
  if (fd_ < 0) throw SerialError(name_ + ": is closed");
  // All or nothing: a partial line would be a garbled one.
  pollfd p{fd_, POLLOUT, 0};
  if (::poll(&p, 1, 0) <= 0 || !(p.revents & POLLOUT)) return false;
  const ssize_t n = ::write(fd_, line.data(), line.size());
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return false;
    fail(name_, "cannot write", errno);
  }
  if (static_cast<std::size_t>(n) < line.size())
    write_line(line.substr(static_cast<std::size_t>(n)));
  return true;
}

SerialPort::ReadStatus SerialPort::read_lines(std::chrono::milliseconds timeout,
                                              std::vector<std::string>& lines) {
  if (fd_ < 0) return ReadStatus::closed;
  const std::size_t before = lines.size();
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(std::max<long>(0, timeout.count())));
  if (ready < 0) {
    if (errno == EINTR) return ReadStatus::timeout;
    fail(name_, "cannot wait to read", errno);
  }
  if (ready == 0) return ReadStatus::timeout;
  bool hung_up = false;
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n == 0) {  // an end of file with POLLHUP is a hang-up; without, nothing more now
      hung_up = (p.revents & POLLHUP) != 0;
      break;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      if (errno == EINTR) continue;
      if (errno == EIO) {  // a pty whose other side is gone, a USB device unplugged
        hung_up = true;
        break;
      }
      fail(name_, "cannot read", errno);
    }
    for (ssize_t i = 0; i < n; ++i) {
      const char c = buf[i];
      if (c == '\n') {
        if (!discarding_) {
          if (!partial_.empty() && partial_.back() == '\r') partial_.pop_back();
          lines.push_back(std::move(partial_));
        }
        partial_.clear();
        discarding_ = false;
      } else if (!discarding_) {
        partial_ += c;
        if (partial_.size() > kMaxRigLineBytes + 1) {  // + 1: a '\r' before the '\n'
          ++overlong_;
          partial_.clear();
          discarding_ = true;
        }
      }
    }
  }
  if (lines.size() > before) return ReadStatus::data;
  if (hung_up || ((p.revents & (POLLHUP | POLLERR)) && !(p.revents & POLLIN))) {
    return ReadStatus::closed;
  }
  return ReadStatus::timeout;
}

}  // namespace smarm
