#include <itplan/io/OutputFile.hpp>

#include <itplan/Error.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <streambuf>

namespace itplan::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& path, const std::string& why) {
  throw OutputError("cannot write '" + path.string() + "': " + why);
}

// A stream buffer over a file descriptor that remembers the first error.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }
  bool flush_all() { return drain() && error_ == 0; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* p = pbase();
    while (p < pptr() && error_ == 0) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        error_ = n < 0 ? errno : EIO;
      else
        p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

// Writes into an open descriptor; the errno of the first failure, or 0.
int write_into(int fd, const std::function<void(std::ostream&)>& write) {
  DescriptorBuffer buffer(fd);
  std::ostream out(&buffer);
  try {
    write(out);
  } catch (...) {
    // A writer that checks its stream throws its own words for the
    // system's (a full disk): the system's are the ones to tell.
    if (buffer.error() != 0) return buffer.error();
    throw;
  }
  out.flush();
  if (!buffer.flush_all()) return buffer.error();
  return out ? 0 : EIO;
}

}  // namespace

OutputPlace output_place(const fs::path& path) {
  if (path.empty()) throw OutputError("expected a file name, found an empty path");
  std::error_code ec;
  fs::path place = path;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (fs::is_symlink(link)) {
    place = fs::canonical(path, ec);
    if (ec) refuse(path, "it is a symbolic link to nothing (" + ec.message() + ")");
  }
  const fs::file_status status = fs::status(place, ec);
  if (!fs::exists(status) || fs::is_regular_file(status)) return {place, OutputKind::file};
  if (fs::is_directory(status)) refuse(path, "it is a folder");
  if (fs::is_character_file(status) || fs::is_fifo(status)) return {place, OutputKind::stream};
  refuse(path, fs::is_block_file(status) ? "it is a block device" : "it is not a file, a device or a FIFO");
}

void write_output(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const OutputPlace place = output_place(path);
  if (place.kind == OutputKind::stream) {
    // A FIFO nobody reads would block the open for ever: refused instead.
    const int fd = ::open(place.path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) refuse(path, errno == ENXIO ? std::string("no process reads the FIFO") : std::strerror(errno));
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    int error = write_into(fd, write);
    if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
    if (error != 0) refuse(path, std::strerror(error));
    return;
  }
  PartialFile file(path, place);
  // O_EXCL and O_NOFOLLOW: the .partial is this call's own, never a link followed.
  const int fd = ::open(file.partial().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) refuse(path, std::strerror(errno));
  int error = 0;
  try {
    error = write_into(fd, write);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) refuse(path, std::strerror(error));
  file.commit();
}

PartialFile::PartialFile(fs::path path, const OutputPlace& place)
    : path_(std::move(path)), place_(place.path), partial_(place.path.string() + ".partial") {
  std::error_code ec;
  fs::remove(partial_, ec);  // made anew: an old .partial, or a link planted there, goes
}

PartialFile::~PartialFile() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(partial_, ec);
}

void PartialFile::commit() {
  std::error_code ec;
  fs::rename(partial_, place_, ec);
  if (ec) refuse(path_, ec.message());  // the destructor removes the .partial
  committed_ = true;
}

}  // namespace itplan::io
