#include "checkpoint_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "case/case_fingerprint.hpp"
#include "io/checkpoint_format.hpp"
#include "core/state_stream.hpp"

namespace polydem {
namespace {

constexpr const char* kPrefix = "step_";
constexpr const char* kSuffix = ".ckpt";

// The step in a checkpoint's file name, or -1 for any other file (temporaries included).
std::int64_t step_of(const std::string& name) {
  const std::string prefix = kPrefix, suffix = kSuffix;
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stoll(digits);
}

}  // namespace

std::string checkpoint_payload(const Simulation& sim, const CaseScript& script) {
  StateWriter out;
  const std::vector<std::string> commands = resolved_commands(script);
  const std::size_t h = out.begin_block("case");
  out.put(case_fingerprint(commands));
  out.put(commands);
  out.end_block(h);
  sim.save_state(out);
  return out.take();
}

std::string CheckpointDirectory::write(const Simulation& sim, const CaseScript& script) const {
  make_directories(dir_);
  char name[64];
  std::snprintf(name, sizeof name, "%s%012lld%s", kPrefix, static_cast<long long>(sim.world().step), kSuffix);
  const std::string path = dir_ + "/" + name;
  write_bytes_atomically(path, seal_checkpoint(checkpoint_payload(sim, script)));
  // Only once the new one is durable do the old ones go; two stay, so a damaged newest one
  // (a disk that lied about fsync) still leaves one to resume from.
  const std::vector<CheckpointFile> files = list();
  for (std::size_t k = 2; k < files.size(); ++k) std::remove(files[k].path.c_str());
  return path;
}

std::vector<CheckpointFile> CheckpointDirectory::list() const {
  std::vector<CheckpointFile> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::int64_t step = step_of(entry.path().filename().string());
    if (step >= 0) files.push_back({entry.path().string(), step});
  }
  std::sort(files.begin(), files.end(), [](const CheckpointFile& a, const CheckpointFile& b) { return a.step > b.step; });
  return files;
}

std::size_t CheckpointDirectory::set_aside(std::string& moved_to) const {
  const std::vector<CheckpointFile> files = list();
  if (files.empty()) return 0;
  for (int n = 1;; ++n) {
    moved_to = dir_ + ".earlier." + std::to_string(n);
    struct stat st;
    if (stat(moved_to.c_str(), &st) != 0) break;
  }
  make_directories(moved_to);
  for (const CheckpointFile& f : files) {
    const std::string to = moved_to + f.path.substr(f.path.find_last_of('/'));
    if (std::rename(f.path.c_str(), to.c_str()) != 0)
      throw std::runtime_error("cannot move the earlier run's checkpoint " + f.path + " to " + to + ": " +
                               std::strerror(errno));
  }
  return files.size();
}

LoadedCheckpoint load_newest_checkpoint(const CheckpointDirectory& dir, const std::function<void(const std::string&)>& warn) {
  const std::vector<CheckpointFile> files = dir.list();
  if (files.empty()) throw StateError("no checkpoint in " + dir.path() + "/ to resume from");
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::ifstream in(files[k].path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    try {
      LoadedCheckpoint loaded{files[k].path, files[k].step, unseal_checkpoint(bytes.str(), files[k].path)};
      return loaded;
    } catch (const StateError& e) {
      warn(std::string(e.what()) + (k + 1 < files.size() ? "; trying the one before, " + files[k + 1].path : ""));
    }
  }
  throw StateError("no usable checkpoint in " + dir.path() + "/ (every one is damaged, see above)");
}

void restore_from_checkpoint(Simulation& sim, CaseScript& script, const LoadedCheckpoint& checkpoint) {
  StateReader in(checkpoint.payload, checkpoint.path);
  StateReader c = in.block("case");
  const auto fingerprint = c.get<std::uint64_t>();
  std::vector<std::string> commands;
  c.get(commands);
  c.expect_end();
  const std::string difference = case_difference(script, commands);
  if (!difference.empty() || fingerprint != case_fingerprint(resolved_commands(script)))
    throw StateError(checkpoint.path + " belongs to another version of the case, which would take another course: " +
                     difference + ". Restore the case (and its -var values), or run without --resume to start over");
  sim.restore(script, in);
}

void resume_from_checkpoint(Simulation& sim, CaseScript& script, const LoadedCheckpoint& checkpoint, RunMonitor* monitor) {
  restore_from_checkpoint(sim, script, checkpoint);
  sim.go_on(script, monitor);
}

}  // namespace polydem
