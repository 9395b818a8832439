// Writing an output where the user said, without harm to what is there: a
// regular file (or none yet) is written through PATH.partial, made anew,
// and a rename, so that a reader never sees half a file; a character
// device or a FIFO (/dev/null, /dev/stdout, a pipe) is written in place,
// as there is nothing to rename over; a symbolic link is followed to its
// target. A folder, a block device, a socket and a link to nothing are
// refused. Every failure (a full disk, /dev/full) is an OutputError naming
// the path, and leaves no .partial behind.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace itplan::io {

enum class OutputKind { file, stream };  // stream: a device or FIFO, written in place

struct OutputPlace {
  std::filesystem::path path;  // the link's target, for a link
  OutputKind kind = OutputKind::file;
};

// Where `path` is written, or OutputError saying why it cannot be.
OutputPlace output_place(const std::filesystem::path& path);

// Writes what `write` puts into the stream to `path`, as above.
void write_output(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// A regular file's PATH.partial, for a writer that makes the file itself
// (GDAL): made anew (an old one, or a link planted there, is removed first),
// renamed over the place by commit(), and removed when the object goes
// without it, as when an exception leaves. Every file output goes through it.
class PartialFile {
 public:
  // `path` as the user gave it, for messages; `place` from output_place (a file).
  PartialFile(std::filesystem::path path, const OutputPlace& place);
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  ~PartialFile();

  const std::filesystem::path& partial() const { return partial_; }
  // Renames the .partial over the place; OutputError naming `path` on failure.
  void commit();

 private:
  std::filesystem::path path_, place_, partial_;
  bool committed_ = false;
};

}  // namespace itplan::io
