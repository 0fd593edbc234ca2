#include "io/file_reading.h"

#include <cctype>
#include <cerrno>
#include <fcntl.h>
#include <unistd.h>

#include "vcrf/error.h"

namespace vcrf {

std::string describe_file_error(const std::error_code& error) {
  std::string text = error.message();
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

std::string why_unreadable(const std::filesystem::path& file) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (error) return describe_file_error(error);
  if (status.type() == std::filesystem::file_type::not_found)
    return describe_file_error(std::make_error_code(std::errc::no_such_file_or_directory));
  if (status.type() == std::filesystem::file_type::directory)
    return describe_file_error(std::make_error_code(std::errc::is_a_directory));
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return describe_file_error(std::error_code(errno, std::generic_category()));
  ::close(fd);
  return "";
}

void require_readable(const std::filesystem::path& file, const std::string& what) {
  const std::string reason = why_unreadable(file);
  if (!reason.empty()) throw InputError("cannot read " + what + " '" + file.string() + "': " + reason);
}

std::string read_whole_file(const std::filesystem::path& file, const std::string& what) {
  require_readable(file, what);
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError("cannot read " + what + " '" + file.string() + "': " +
                     describe_file_error(std::error_code(errno, std::generic_category())));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::error_code error(errno, std::generic_category());
      ::close(fd);
      throw InputError("cannot read " + what + " '" + file.string() + "': " + describe_file_error(error));
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace vcrf
