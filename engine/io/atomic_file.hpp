#pragma once
// Files are written to NAME.PID.tmp, flushed, fsynced and renamed over NAME, so a reader (or a
// crash half-way) never sees a half-written file: there is the old one or the new one. A write
// that fails (disk full, no permission) removes its temporary and throws naming the file.
#include <functional>
#include <ostream>
#include <string>

namespace polydem {

// Calls `fill` with a stream to the temporary file; throws std::runtime_error naming the path
// when the file cannot be written (disk full, no permission).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);

// The same for bytes already in memory (checkpoints), made durable before they become visible
// and after: the data is fsynced before the rename, the directory after it, so that even a
// power cut leaves the old file or the complete new one.
void write_bytes_atomically(const std::string& path, const std::string& bytes);

// The temporary name a writer of `path` uses: unique to this process.
std::string temporary_path(const std::string& path);

// Makes the written temporary `tmp` durable and renames it over `path` (then syncs the
// directory); on failure removes `tmp` and throws std::runtime_error with the reason.
void publish_atomically(const std::string& tmp, const std::string& path);

// Creates the directory and its parents; throws std::runtime_error naming the path on failure.
void make_directories(const std::string& path);

// Shortest text that reads back as exactly the same double.
std::string exact(double value);

}  // namespace polydem
