// A serial line to a rig over POSIX termios: 115200 baud, 8N1, raw (no echo, no line
// editing, no flow control), read a line at a time. Works on a USB serial device
// (/dev/ttyACM0, /dev/ttyUSB0) and on either end of a pseudo-terminal (a pty master comes from
// open_pty()). Not thread-safe: one thread reads and writes it (RigSession's run()).
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace smarm {

/// A port that cannot be opened, configured, read or written: the message names the device
/// and the reason ("/dev/ttyACM0: cannot open (No such file or directory)").
class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SerialPort {
 public:
  /// Opens `device` read-write (no controlling terminal), sets 115200 8N1 raw and drops
  /// whatever was waiting in its input. Throws SerialError naming the device.
  static SerialPort open(const std::string& device);
  /// A new pseudo-terminal pair (posix_openpt): the port is the master; the slave, whose path
  /// goes to `slave_path` (/dev/pts/N), is set raw and held open by the port, so that a
  /// program may open and close it while the master keeps working. Throws SerialError.
  static SerialPort open_pty(std::string& slave_path);

  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  /// Writes the whole line (which should end in '\n'), waiting up to `timeout` for room.
  /// Throws SerialError when the device is gone or stays full that long.
  void write_line(std::string_view line,
                  std::chrono::milliseconds timeout = std::chrono::milliseconds(100));
  /// The same, but never blocks: false when the line does not fit now (nothing written).
  /// Throws SerialError when the device is gone.
  bool try_write_line(std::string_view line);

  /// What read_lines() found.
  enum class ReadStatus {
    data,     ///< At least one complete line was appended.
    timeout,  ///< None within the timeout (part of a line may be buffered).
    closed,   ///< The other end hung up (unplugged, or the pty's other side closed).
  };
  /// Waits up to `timeout` for input and appends each complete line (without its '\n' and
  /// any '\r') to `lines`. A line over kMaxRigLineBytes is dropped up to its end and
  /// counted in overlong_lines(). Throws SerialError on a read error other than a hang-up.
  ReadStatus read_lines(std::chrono::milliseconds timeout, std::vector<std::string>& lines);

  /// Lines dropped for being too long, since the port was opened.
  long overlong_lines() const { return overlong_; }
  /// The device's path, for messages.
  const std::string& name() const { return name_; }
  bool is_open() const { return fd_ >= 0; }
  /// Closes the port now (the destructor does too).
  void close();

 private:
  SerialPort(int fd, std::string name, int held_fd = -1);
  int fd_ = -1;
  int held_fd_ = -1;  ///< A pty's slave, held open so the master never hangs up.
  std::string name_;
  std::string partial_;      ///< The bytes after the last '\n'.
  bool discarding_ = false;  ///< Inside an overlong line: drop up to its '\n'.
  long overlong_ = 0;
};

}  // namespace smarm
