#include "case_reader.hpp"

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "../core/default_stages.hpp"
#include "../core/memory_estimate.hpp"
#include "../core/stages.hpp"
#include "../core/state_stream.hpp"
#include "../io/checkpoint_format.hpp"

namespace polydem {
namespace {

struct Word {
  std::string text;
  int column;  // 1-based, in the original line
};

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

bool valid_variable_name(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// The most one line may hold once its variables are substituted: far beyond any real case (a
// list of 255 radii is a few kilobytes), far below what would exhaust memory.
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

const char* const kCommandList =
    "variable, timestep, gravity, plugin, include, print, read_checkpoint, run, checkpoint, sort, broadphase, "
    "narrowphase, force, integrator, source, boundary, probe, output";

class Reader {
 public:
  Reader(std::string name, const Variables& cli, Registry& registry, std::string base_dir)
      : name_(std::move(name)), cli_(cli), registry_(registry), base_dir_(std::move(base_dir)) {
    script_.path = name_;
  }

  CaseScript read(std::istream& in) {
    read_lines(in);
    for (const auto& [k, v] : cli_)
      if (!script_.variables.count(k)) script_.variables[k] = v;
    std::string declared;
    for (const std::string& n : declared_) declared += (declared.empty() ? "" : ", ") + n;
    for (const auto& [k, v] : cli_)
      if (!used_.count(k) && !declared_.count(k))
        script_.warnings.push_back("-var " + k + ": no line of " + name_ + " uses ${" + k + "}, so it changes nothing" +
                                   (declared.empty() ? "" : "; the case's variables are " + declared));
    if (script_.commands.empty()) script_.warnings.push_back(name_ + " has no commands: nothing to run");
    else if (std::none_of(script_.commands.begin(), script_.commands.end(),
                          [](const Command& c) { return c.type == CommandType::Run; }))
      script_.warnings.push_back(name_ + " has no 'run' line: no step will be taken");
    warn_probes_after_the_last_run();
    script_.not_runnable = polygons_without_a_polygon_law();
    return std::move(script_);
  }

 private:
  // A probe samples after steps; one declared after the last run samples none, and its file holds
  // only a header (outputs that write the final state at the end are fine there).
  void warn_probes_after_the_last_run() {
    std::size_t last_run = script_.commands.size();
    for (std::size_t k = 0; k < script_.commands.size(); ++k)
      if (script_.commands[k].type == CommandType::Run) last_run = k;
    if (last_run == script_.commands.size()) return;
    for (std::size_t k = last_run + 1; k < script_.commands.size(); ++k) {
      const Command& c = script_.commands[k];
      if (c.type == CommandType::Stage && c.plugin->kind == StageKind::Probe)
        script_.warnings.push_back(c.where.file + ":" + std::to_string(c.where.line) + ": probe " + c.plugin->name +
                                   " comes after the last 'run' (line " +
                                   std::to_string(script_.commands[last_run].where.line) +
                                   "): it samples no step, so its file will hold no data; move it before the 'run'");
    }
  }

  void read_lines(std::istream& in) {
    std::string raw;
    while (std::getline(in, raw)) {
      ++line_no_;
      line_text_ = raw;
      if (!raw.empty() && raw.back() == '\r') line_text_.pop_back();
      // A byte-order mark, as some editors save UTF-8: not part of the first command's name.
      if (line_no_ == 1 && line_text_.rfind("\xEF\xBB\xBF", 0) == 0) line_text_.erase(0, 3);
      read_line();
    }
  }

  // A file a line names (plugin load, include, read_checkpoint): as given when found from the
  // current folder, else beside the file being read.
  std::string resolve(const std::string& path) const {
    if (!path.empty() && path[0] != '/' && !exists(path) && exists(base_dir_ + "/" + path)) return base_dir_ + "/" + path;
    return path;
  }

  // `include PATH`: PATH's lines, read here as if they stood in this file, each error and command
  // located at PATH's line. A file that includes itself, directly or not, is refused.
  void include(const Word& word) {
    const std::string path = resolve(word.text);
    struct stat st;
    std::ifstream in(path);
    if (!in || stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      fail(&word, !exists(path) ? "include: no such file '" + word.text + "' (from here or from " + base_dir_ + "/)"
                                : "include: '" + word.text + "' is not a regular readable file");
    if (including_.size() >= 16) fail(&word, "include: nested 16 deep; does a file include itself?");
    const std::string identity = std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
    for (const std::string& open : including_)
      if (open == identity) fail(&word, "include: '" + word.text + "' is already being read (it includes itself)");
    including_.push_back(identity);
    const std::string name = name_, text = line_text_, dir = base_dir_;
    const int line = line_no_;
    const std::size_t slash = path.find_last_of('/');
    name_ = path;
    base_dir_ = slash == std::string::npos ? "." : path.substr(0, slash);
    line_no_ = 0;
    read_lines(in);
    name_ = name;
    base_dir_ = dir;
    line_no_ = line;
    line_text_ = text;
    including_.pop_back();
  }

  // `read_checkpoint PATH`: read and checked now (a missing or damaged file is the case's error,
  // found by --check), applied when executed. The world it holds replaces every body, so no
  // source or boundary may come before it.
  void read_checkpoint(const Word& command, const Word& word) {
    if (bodies_made_) fail(&command, "read_checkpoint replaces every body and wall: put it before any source or boundary line");
    if (read_checkpoint_) fail(&command, "a second read_checkpoint; a case takes its world from one checkpoint");
    const std::string path = resolve(word.text);
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(&word, "read_checkpoint: cannot read '" + word.text + "'" + (exists(path) ? "" : ": no such file"));
    std::stringstream bytes;
    bytes << in.rdbuf();
    Command c = make(CommandType::ReadCheckpoint, command);
    c.message = path;
    try {
      c.payload = unseal_checkpoint(bytes.str(), path);
    } catch (const StateError& e) {
      fail(&word, std::string("read_checkpoint: ") + e.what());
    }
    read_checkpoint_ = true;
    have_timestep_ = true;  // the checkpoint's
    script_.commands.push_back(std::move(c));
  }

  CaseLocation at(const Word* w) const {
    CaseLocation loc{name_, line_no_, 0, line_text_, ""};
    if (w) {
      loc.column = w->column;
      loc.word = w->text;
    }
    return loc;
  }
  [[noreturn]] void fail(const Word* w, const std::string& message) const { throw CaseError(at(w), message); }

  std::vector<Word> split() const {
    std::vector<Word> words;
    const std::string& s = line_text_;
    std::size_t k = 0;
    while (k < s.size()) {
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size() || s[k] == '#') break;
      const std::size_t start = k;
      while (k < s.size() && !std::isspace(static_cast<unsigned char>(s[k])) && s[k] != '#') ++k;
      words.push_back({s.substr(start, k - start), static_cast<int>(start) + 1});
      refuse_invisible_space(words.back());
    }
    return words;
  }

  // A space that looks like one but is not (pasted from a web page or a word processor) would
  // make 'timestep' unknown with the word looking exactly right: name it instead.
  void refuse_invisible_space(const Word& w) const {
    static const std::pair<const char*, const char*> kSpaces[] = {
        {"\xC2\xA0", "a no-break space (U+00A0)"},       {"\xE2\x80\xAF", "a narrow no-break space (U+202F)"},
        {"\xE2\x80\x8B", "a zero-width space (U+200B)"}, {"\xE3\x80\x80", "an ideographic space (U+3000)"},
        {"\xEF\xBB\xBF", "a byte-order mark (U+FEFF)"},  {"\xE2\x80\x82", "an en space (U+2002)"},
        {"\xE2\x80\x83", "an em space (U+2003)"},        {"\xE2\x80\x89", "a thin space (U+2009)"}};
    for (const auto& [bytes, name] : kSpaces) {
      const std::size_t at = w.text.find(bytes);
      if (at == std::string::npos) continue;
      Word where{w.text, w.column + static_cast<int>(at)};
      fail(&where, std::string("'") + w.text + "' holds " + name + " at column " + std::to_string(where.column) +
                       ", which is not a space to the case reader: type a plain space");
    }
  }

  // Replaces every ${name} in the word. Command-line values win over `variable` lines.
  // `budget` is what the line may still grow to: without it a few hundred bytes of variables,
  // each the last one repeated eight times, ask for gigabytes (the fuzz target's out-of-memory,
  // tests/case/test_case_reader_fuzz_findings.cpp).
  void substitute(Word& w, std::size_t& budget) const {
    std::string out;
    std::size_t k = 0;
    auto grow = [&](std::size_t bytes) {
      if (bytes > budget)
        fail(&w, "line " + std::to_string(line_no_) + " is longer than " + std::to_string(kMaxLineBytes) +
                     " bytes once its variables are substituted");
      budget -= bytes;
    };
    while (k < w.text.size()) {
      if (w.text[k] == '$' && k + 1 < w.text.size() && w.text[k + 1] == '{') {
        const std::size_t close = w.text.find('}', k + 2);
        if (close == std::string::npos) fail(&w, "unclosed '${' in '" + w.text + "'; write ${name}");
        const std::string name = w.text.substr(k + 2, close - k - 2);
        if (name.find_first_of("${") != std::string::npos)
          fail(&w, "'" + w.text + "': a variable's name cannot hold '$' or '{' (variables do not nest); write ${name}");
        auto cli = cli_.find(name);
        auto file = script_.variables.find(name);
        const std::string* value = cli != cli_.end()                   ? &cli->second
                                   : file != script_.variables.end() ? &file->second
                                                                     : nullptr;
        if (value) {
          used_.insert(name);
          grow(value->size());
          out += *value;
        } else {
          std::string known;
          for (const auto& [n, v] : script_.variables) known += (known.empty() ? "" : ", ") + n;
          for (const auto& [n, v] : cli_)
            if (!script_.variables.count(n)) known += (known.empty() ? "" : ", ") + n;
          fail(&w, "undefined variable '" + name + "'; defined so far: " + (known.empty() ? "none" : known) +
                       " (define it with 'variable " + name + " VALUE' or -var " + name + " VALUE)");
        }
        k = close + 1;
      } else {
        grow(1);
        out += w.text[k++];
      }
    }
    w.text = std::move(out);
  }

  void expect_count(const std::vector<Word>& w, std::size_t n, const std::string& usage) const {
    if (w.size() < n) fail(&w[0], "'" + w[0].text + "' needs more words; usage: " + usage);
    if (w.size() > n) fail(&w[n], "unexpected word '" + w[n].text + "'; usage: " + usage);
  }

  double real_word(const Word& w, const ParamSpec& spec) const {
    try {
      return parse_real(spec, w.text);
    } catch (const ParamError& e) {
      fail(&w, e.what());
    }
  }

  void read_line() {
    std::vector<Word> words = split();
    if (words.empty()) return;
    // The variable's name is not substituted (so 'variable seed 7' can follow -var seed 3).
    std::size_t budget = kMaxLineBytes;
    for (std::size_t k = 0; k < words.size(); ++k)
      if (!(k == 1 && words[0].text == "variable")) substitute(words[k], budget);
    const std::string& cmd = words[0].text;
    resolved_.clear();
    for (const Word& w : words) resolved_ += (resolved_.empty() ? "" : " ") + w.text;

    if (cmd == "variable") {
      expect_count(words, 3, "variable NAME VALUE");
      if (!valid_variable_name(words[1].text))
        fail(&words[1], "'" + words[1].text + "' is not a variable name (letters, digits, _; not starting with a digit)");
      if (!cli_.count(words[1].text)) script_.variables[words[1].text] = words[2].text;
      declared_.insert(words[1].text);
      return;
    }
    if (cmd == "timestep") {
      expect_count(words, 2, "timestep DT (seconds)");
      ParamSpec spec{"timestep", ParamType::Real, std::nullopt, "s", "", {}, 0.0, std::nullopt, true};
      Command c = make(CommandType::Timestep, words[0]);
      c.timestep = real_word(words[1], spec);
      have_timestep_ = true;
      script_.commands.push_back(std::move(c));
      return;
    }
    if (cmd == "gravity") {
      expect_count(words, 3, "gravity GX GY (m/s^2)");
      ParamSpec spec{"gravity", ParamType::Real, std::nullopt, "m/s^2", "", {}, std::nullopt, std::nullopt};
      Command c = make(CommandType::Gravity, words[0]);
      c.gravity = Vec2(real_word(words[1], spec), real_word(words[2], spec));
      script_.commands.push_back(std::move(c));
      return;
    }
    if (cmd == "run") {
      const std::string usage = "run N [until settled [tolerance R] [hold T]]";
      if (words.size() < 2) fail(&words[0], "'run' needs a step count; usage: " + usage);
      ParamSpec spec{"run", ParamType::Integer, std::nullopt, "", "", {}, 0.0, std::nullopt};
      Command c = make(CommandType::Run, words[0]);
      try {
        c.steps = parse_integer(spec, words[1].text);
      } catch (const ParamError& e) {
        fail(&words[1], e.what());
      }
      if (words.size() > 2) {
        if (words[2].text != "until") fail(&words[2], "unexpected word '" + words[2].text + "'; usage: " + usage);
        if (words.size() < 4 || words[3].text != "settled")
          fail(words.size() < 4 ? &words[2] : &words[3], "expected 'until settled'; usage: " + usage);
        static const std::vector<ParamSpec> settle_keys = {
            {"tolerance", ParamType::Real, "1e-5", "", "kinetic energy per particle over m g d", {}, 0.0, {}, true},
            {"hold", ParamType::Real, "0.1", "s", "how long it must stay below", {}, 0.0, {}},
        };
        std::vector<std::string> rest;
        for (std::size_t k = 4; k < words.size(); ++k) rest.push_back(words[k].text);
        try {
          const ParamSet p = ParamSet::parse(settle_keys, rest);
          c.until_settled = true;
          c.settle_tolerance = p.real("tolerance");
          c.settle_hold = p.real("hold");
        } catch (const ParamError& e) {
          fail(e.word >= 0 ? &words[4 + e.word] : &words[3], std::string("'until settled': ") + e.what());
        }
      }
      if (!have_timestep_) fail(&words[0], "'run' before any 'timestep' line; set the time step first, e.g. 'timestep 1e-5'");
      script_.commands.push_back(std::move(c));
      return;
    }
    if (cmd == "include") {
      expect_count(words, 2, "include PATH");
      return include(words[1]);
    }
    if (cmd == "read_checkpoint") {
      expect_count(words, 2, "read_checkpoint PATH");
      return read_checkpoint(words[0], words[1]);
    }
    if (cmd == "print") {
      Command c = make(CommandType::Print, words[0]);
      for (std::size_t k = 1; k < words.size(); ++k) c.message += (k > 1 ? " " : "") + words[k].text;
      script_.commands.push_back(std::move(c));
      return;
    }
    if (cmd == "checkpoint") {
      script_.checkpoint_every = every_steps(words, "checkpoint every N (steps; 0: never)");
      return;
    }
    if (cmd == "sort") {
      Command c = make(CommandType::Sort, words[0]);
      c.sort_every = every_steps(words, "sort every N (steps; 0: never; default 1000)");
      script_.commands.push_back(std::move(c));
      return;
    }
    if (cmd == "plugin") {
      if (words.size() < 2 || words[1].text != "load")
        fail(words.size() < 2 ? &words[0] : &words[1], "expected 'plugin load PATH'");
      expect_count(words, 3, "plugin load PATH");
      const std::string path = resolve(words[2].text);
      try {
        if (!registry_.load_library(path))
          registry_.note(name_ + ":" + std::to_string(line_no_) + ": plugin library '" + words[2].text +
                         "' is loaded already; this line does nothing");
      } catch (const RegistryError& e) {
        fail(&words[2], e.what());
      }
      return;
    }
    for (StageKind kind : kAllStageKinds)
      if (cmd == to_string(kind)) return read_stage(kind, words);
    fail(&words[0], "unknown command '" + cmd + "'; commands are " + kCommandList);
  }

  // The N of 'COMMAND every N', a step count (0 allowed).
  long long every_steps(const std::vector<Word>& words, const std::string& usage) {
    expect_count(words, 3, usage);
    if (words[1].text != "every") fail(&words[1], "expected 'every'; usage: " + usage);
    ParamSpec spec{words[0].text, ParamType::Integer, std::nullopt, "steps", "", {}, 0.0, std::nullopt};
    try {
      return parse_integer(spec, words[2].text);
    } catch (const ParamError& e) {
      fail(&words[2], e.what());
    }
  }

  Command make(CommandType type, const Word& w) const {
    Command c;
    c.type = type;
    c.where = at(&w);
    c.text = resolved_;
    return c;
  }

  void read_stage(StageKind kind, const std::vector<Word>& words) {
    bodies_made_ = bodies_made_ || kind == StageKind::Source || kind == StageKind::Boundary;
    if (words.size() < 2)
      fail(&words[0], "'" + words[0].text + "' needs a plugin name; available: " + registry_.names_of_kind(kind));
    const PluginInfo* info = registry_.find(kind, words[1].text);
    if (!info)
      fail(&words[1], "unknown " + std::string(describe(kind)) + " '" + words[1].text +
                          "'; available: " + registry_.names_of_kind(kind));
    std::vector<std::string> rest;
    for (std::size_t k = 2; k < words.size(); ++k) rest.push_back(words[k].text);
    // The word an error points at: a bad value, or the key itself when the key is the problem.
    auto word_for = [&](const ParamError& e) -> const Word* {
      if (e.word >= 0 && static_cast<std::size_t>(e.word) + 2 < words.size()) return &words[e.word + 2];
      for (std::size_t k = 2; k < words.size(); k += 2)
        if (words[k].text == e.key) return e.at_value && k + 1 < words.size() ? &words[k + 1] : &words[k];
      return &words[1];
    };
    Command c = make(CommandType::Stage, words[0]);
    c.plugin = info;
    try {
      ParamSet params = ParamSet::parse(info->params, rest);
      c.stage = info->create(params);
      if (const auto* source = dynamic_cast<const Source*>(c.stage.get())) check_memory(*source, words);
      if (const auto* observer = dynamic_cast<const Observer*>(c.stage.get())) check_files(*observer, words);
      if (const auto* source = dynamic_cast<const Source*>(c.stage.get()); source && source->makes_polygons() &&
                                                                           !polygon_source_)
        polygon_source_ = at(&words[1]);
      if (const auto* law = dynamic_cast<const ForceLaw*>(c.stage.get())) {
        force_handles_polygons_ = law->handles(ShapeKind::Polygon, ShapeKind::Polygon);
        force_name_ = info->name;
        force_line_ = line_no_;
      }
    } catch (const CaseError&) {
      throw;
    } catch (const ParamError& e) {
      fail(word_for(e), std::string(describe(kind)) + " '" + info->name + "': " + e.what());
    } catch (const std::exception& e) {
      fail(&words[1], std::string(describe(kind)) + " '" + info->name + "': " + e.what());
    }
    script_.commands.push_back(std::move(c));
  }

  // At the first source that makes polygons, the refusal of a case whose force law (its last
  // `force` line, or the default) models disc contacts only: it would fail at the first pair.
  std::optional<CaseError> polygons_without_a_polygon_law() const {
    if (!polygon_source_) return std::nullopt;
    std::string law = force_name_, where = "line " + std::to_string(force_line_);
    bool handles = force_handles_polygons_;
    if (force_line_ == 0) {
      law = default_stage(StageKind::Force);
      where = "the default: the case has no 'force' line";
      const PluginInfo& info = registry_.get(StageKind::Force, law);
      const auto stage = info.create(ParamSet::parse(info.params, {}));
      handles = static_cast<const ForceLaw&>(*stage).handles(ShapeKind::Polygon, ShapeKind::Polygon);
    }
    if (handles) return std::nullopt;
    return CaseError(*polygon_source_, "this source makes polygons, and force '" + law + "' (" + where +
                                           ") handles only disc contacts: add 'force overlap_area'");
  }

  // Refuses, at the observer's line, a file that would leave the output directory, or that
  // another line (or the run itself) writes too: the second writer would clobber the first.
  void check_files(const Observer& observer, const std::vector<Word>& words) {
    const Word* at = &words[1];
    for (std::size_t k = 2; k + 1 < words.size(); k += 2)
      if (words[k].text == "file") at = &words[k + 1];
    for (const std::string& name : observer.files()) {
      if (name.empty() || name.front() == '/')
        fail(at, "file '" + name + "': name a file inside the output directory (--out), not an absolute path");
      std::istringstream parts(name);
      for (std::string part; std::getline(parts, part, '/');)
        if (part == "..") fail(at, "file '" + name + "': '..' would write outside the output directory (--out)");
      static const char* const kRunFiles[] = {"summary.json", "final.csv", "failed_state.csv", "checkpoint", "log.polydem",
                                              ".polydem.lock"};
      for (const char* own : kRunFiles)
        if (name == own) fail(at, "file '" + name + "' is written by every run itself: choose another name");
      const auto [it, fresh] = files_.emplace(name, line_no_);
      if (!fresh)
        fail(at, "file '" + name + "' is written by line " + std::to_string(it->second) +
                     " too: give one of them another 'file'");
    }
  }

  // Refuses, at the source's line, particle counts that cannot fit in this machine's memory.
  void check_memory(const Source& source, const std::vector<Word>& words) {
    expected_particles_ += static_cast<double>(source.expected_particles());
    const double need = expected_particles_ * kBytesPerParticleEstimate, have = physical_memory_bytes();
    if (have <= 0 || need <= have) return;
    const Word* at = &words[1];
    for (std::size_t k = 2; k + 1 < words.size(); k += 2)
      if (words[k].text == "count") at = &words[k + 1];
    std::ostringstream m;
    m.precision(3);
    m << "the case's sources make " << expected_particles_ << " particles, which need about " << need / (1 << 30)
      << " GiB (about " << kBytesPerParticleEstimate / 1024 << " KiB each); this machine has " << have / (1 << 30)
      << " GiB: lower 'count'";
    fail(at, m.str());
  }

  std::string name_;
  mutable std::set<std::string> used_;  // variables some line substitutes (substitute() is const)
  std::set<std::string> declared_;      // names of `variable` lines
  double expected_particles_ = 0;
  std::map<std::string, int> files_;  // every observer's file -> the line that writes it
  std::optional<CaseLocation> polygon_source_;  // the first source that makes polygons
  bool bodies_made_ = false;      // a source or boundary line was read
  bool read_checkpoint_ = false;  // a read_checkpoint line was read
  std::vector<std::string> including_;  // the files being read by include, as device:inode
  std::string force_name_;  // the last force line's law, and its line (0: none, the default)
  int force_line_ = 0;
  bool force_handles_polygons_ = false;
  const Variables& cli_;
  Registry& registry_;
  std::string base_dir_;
  CaseScript script_;
  int line_no_ = 0;
  std::string line_text_;
  std::string resolved_;  // the current line's words after substitution
  bool have_timestep_ = false;
};

}  // namespace

CaseScript read_case_text(const std::string& text, const std::string& name, const Variables& cli,
                          Registry& registry, const std::string& base_dir) {
  std::istringstream in(text);
  return Reader(name, cli, registry, base_dir).read(in);
}

CaseScript read_case_file(const std::string& path, const Variables& cli, Registry& registry) {
  struct stat st;
  std::ifstream in(path);
  if (!in || stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    CaseLocation loc{path, 0, 0, "", ""};
    throw CaseError(loc, !exists(path) ? "no such case file" : "cannot read the case file (not a regular readable file)");
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  return Reader(path, cli, registry, dir).read(in);
}

}  // namespace polydem
