// The case reader: every error names file:line:column and the offending word (so an editor can
// jump there), and the accepted language (comments, CRLF, variables, run totals, stage lines)
// reads as documented in case/case_reader.hpp.
#include "case/case_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "builtin_plugins.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class CaseReader : public ::testing::Test {
 protected:
  CaseReader() { register_builtin_plugins(registry); }

  CaseScript read(const std::string& text, const Variables& vars = {}) {
    return read_case_text(text, "test.case", vars, registry);
  }

  // Reads `text`, which must fail, and checks where the error points and what it says.
  CaseError expect_error(const std::string& text, int line, int column, const std::string& word,
                         const std::vector<std::string>& message_parts, const Variables& vars = {}) {
    try {
      read(text, vars);
    } catch (const CaseError& e) {
      const std::string what = e.what();
      const std::string position = "test.case:" + std::to_string(line) + ":" + std::to_string(column) + ":";
      EXPECT_TRUE(contains(what, position)) << "expected " << position << " in:\n" << what;
      EXPECT_TRUE(contains(what, word)) << "expected '" << word << "' in:\n" << what;
      EXPECT_EQ(e.where().file, "test.case");
      EXPECT_EQ(e.where().line, line) << what;
      EXPECT_EQ(e.where().column, column) << what;
      EXPECT_EQ(e.where().word, word) << what;
      for (const std::string& part : message_parts)
        EXPECT_TRUE(contains(e.message(), part)) << "expected '" << part << "' in the message:\n" << e.message();
      return e;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a CaseError: " << e.what();
      throw;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return CaseError({}, "");
  }

  Registry registry;
};

// --- errors ------------------------------------------------------------------------------------

TEST_F(CaseReader, AByteOrderMarkIsNotPartOfTheFirstCommand) {
  const CaseScript ok = read("\xEF\xBB\xBFtimestep 1e-5\nrun 1\n");
  ASSERT_EQ(ok.commands.size(), 2u);
  EXPECT_EQ(ok.commands[0].type, CommandType::Timestep);
}

TEST_F(CaseReader, ASpaceThatIsNotASpaceIsNamed) {
  // Before, "unknown command 'timestep 1e-5'" with the word looking exactly right.
  expect_error("gravity 0 -9.81\ntimestep\xC2\xA0" "1e-5\n", 2, 9, "timestep\xC2\xA0" "1e-5", {"no-break space (U+00A0)", "plain space"});
  expect_error("timestep 1e-5 \xE2\x80\x8B\n", 1, 15, "\xE2\x80\x8B", {"zero-width space (U+200B)"});
}

TEST_F(CaseReader, ANestedVariableIsNamedAsSuch) {
  // Before: "undefined variable '${n'; ... (define it with 'variable ${n VALUE' ...)".
  expect_error("variable n 3\ntimestep ${${n}}\n", 2, 10, "${${n}}", {"variables do not nest"});
}

TEST_F(CaseReader, AVarThatNoLineUsesIsWarned) {
  const std::string text = "variable count 10\nvariable seed 1\ntimestep 1e-5\nsource fill_region xlo 0 xhi 1 ylo 0 "
                           "yhi 1 count ${count} radii 0.01 seed ${seed}\nrun 1\n";
  const CaseScript typo = read(text, {{"cuont", "150"}});
  ASSERT_EQ(typo.warnings.size(), 1u);
  EXPECT_TRUE(contains(typo.warnings[0], "-var cuont: no line of test.case uses ${cuont}")) << typo.warnings[0];
  EXPECT_TRUE(contains(typo.warnings[0], "count, seed")) << typo.warnings[0];
  EXPECT_TRUE(read(text, {{"count", "5"}, {"seed", "2"}}).warnings.empty());
  // Declared but unused (a variable the case keeps for a twin file) is not a typo.
  EXPECT_TRUE(read("variable half 1\ntimestep 1e-5\nrun 1\n", {{"half", "2"}}).warnings.empty());
}

// include PATH: the file's lines as if they stood there, found beside the including file, each
// error at the included file's line; a file that includes itself is refused, not followed.
TEST_F(CaseReader, IncludeReadsAnotherFileInPlace) {
  const std::string dir = test::temp_dir("include");
  std::ofstream(dir + "/walls.inc") << "# the box\nboundary box xlo 0 xhi 1 ylo 0 yhi 1\ngravity 0 ${g}\n";
  std::ofstream(dir + "/bad.inc") << "timestep 1e-5\nforce hook\n";
  std::ofstream(dir + "/loop.inc") << "include loop.inc\n";
  std::ofstream(dir + "/main.case") << "variable g -9.81\ntimestep 1e-5\ninclude walls.inc\nprint g is ${g}\nrun 10\n";
  Registry r;
  register_builtin_plugins(r);
  const CaseScript s = read_case_file(dir + "/main.case", {}, r);
  ASSERT_EQ(s.commands.size(), 5u);  // timestep, boundary, gravity, print, run
  EXPECT_EQ(s.commands[1].where.file, dir + "/walls.inc");
  EXPECT_EQ(s.commands[1].where.line, 2);
  EXPECT_EQ(s.commands[2].gravity, Vec2(0, -9.81));
  EXPECT_EQ(s.commands[3].type, CommandType::Print);
  EXPECT_EQ(s.commands[3].message, "g is -9.81");
  EXPECT_EQ(s.commands[4].where.file, dir + "/main.case");
  EXPECT_EQ(s.commands[4].where.line, 5);
  try {
    std::ofstream(dir + "/main.case") << "include bad.inc\nrun 1\n";
    read_case_file(dir + "/main.case", {}, r);
    ADD_FAILURE() << "an error in the included file";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.where().file, dir + "/bad.inc");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().word, "hook");
  }
  try {
    read("include " + dir + "/loop.inc\n");
    ADD_FAILURE() << "a file that includes itself";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.where().file, dir + "/loop.inc");  // where it includes itself again
    EXPECT_EQ(e.where().word, "loop.inc");
    EXPECT_TRUE(contains(e.message(), "already being read")) << e.message();
  }
  expect_error("include nowhere.inc\n", 1, 9, "nowhere.inc", {"no such file 'nowhere.inc'"});
}

TEST_F(CaseReader, AProbeAfterTheLastRunIsWarned) {
  const CaseScript late = read("timestep 1e-5\nrun 10\nprobe wall_force every 5\noutput particles_csv\n");
  ASSERT_EQ(late.warnings.size(), 1u);  // the output writes the final state at the end: fine there
  EXPECT_TRUE(contains(late.warnings[0], "test.case:3: probe wall_force comes after the last 'run' (line 2)"))
      << late.warnings[0];
  EXPECT_TRUE(read("timestep 1e-5\nprobe wall_force every 5\nrun 10\nrun 5\n").warnings.empty());
  EXPECT_EQ(read("timestep 1e-5\nrun 10\nprobe wall_force every 5\nrun 5\n").warnings.size(), 0u);
}

TEST_F(CaseReader, ACaseWithNothingToRunIsWarned) {
  const CaseScript empty = read("# only a comment\n");
  ASSERT_EQ(empty.warnings.size(), 1u);
  EXPECT_TRUE(contains(empty.warnings[0], "test.case has no commands")) << empty.warnings[0];
  const CaseScript no_run = read("timestep 1e-5\n");
  ASSERT_EQ(no_run.warnings.size(), 1u);
  EXPECT_TRUE(contains(no_run.warnings[0], "has no 'run' line")) << no_run.warnings[0];
  EXPECT_TRUE(read("timestep 1e-5\nrun 0\n").warnings.empty());
}

TEST_F(CaseReader, SortTakesEveryAndAStepCount) {
  const CaseScript ok = read("timestep 1e-5\nsort every 250\nrun 10\nsort every 0\n");
  ASSERT_EQ(ok.commands.size(), 4u);
  EXPECT_EQ(ok.commands[1].type, CommandType::Sort);
  EXPECT_EQ(ok.commands[1].sort_every, 250);
  EXPECT_EQ(ok.commands[3].sort_every, 0);
  expect_error("sort 1000", 1, 1, "sort", {"sort every N"});
  expect_error("sort each 1000", 1, 6, "each", {"expected 'every'", "sort every N"});
  expect_error("sort every -5", 1, 12, "-5", {"sort"});
  expect_error("sort every often", 1, 12, "often", {"sort"});
}

TEST_F(CaseReader, UnknownCommandListsCommands) {
  const CaseError e = expect_error("timestep 1e-5\n  frobnicate 3\n", 2, 3, "frobnicate",
                                   {"unknown command 'frobnicate'", "variable, timestep, gravity, plugin, include, print, read_checkpoint, run",
                                    "broadphase", "narrowphase", "force", "integrator", "source", "boundary",
                                    "probe", "output"});
  EXPECT_EQ(e.where().line_text, "  frobnicate 3");
  // The line is printed with the word underlined, as a compiler does.
  EXPECT_TRUE(contains(e.what(), "\n      frobnicate 3\n      ^" + std::string(9, '~'))) << e.what();
}

TEST_F(CaseReader, UnknownPluginListsAvailable) {
  expect_error("force hook kn 1e5", 1, 7, "hook", {"unknown force law 'hook'", "available: hooke"});
  expect_error("broadphase grid", 1, 12, "grid", {"available: brute_force"});
}

TEST_F(CaseReader, StageWithoutPluginName) {
  expect_error("timestep 1e-5\n\nforce\n", 3, 1, "force", {"needs a plugin name", "available: hooke"});
  expect_error("source   # nothing", 1, 1, "source", {"available: fill_region"});
}

TEST_F(CaseReader, BadParameterValuePointsAtTheValue) {
  expect_error("force hooke kn -5", 1, 16, "-5", {"force law 'hooke'", "'kn' must be > 0"});
  expect_error("force hooke friction lots", 1, 22, "lots", {"'friction' expects a finite number"});
  expect_error("boundary box xhi 1 yhi 1 side_walls maybe", 1, 37, "maybe", {"'side_walls' expects yes or no"});
}

// Outputs may not clobber each other, the run's own files, or anything outside --out.
TEST_F(CaseReader, TwoOutputsWritingOneFileAreRefusedNamingBothLines) {
  expect_error("output thermo every 10 file x.csv\n# a comment\nprobe wall_force every 10 file x.csv\n", 3, 32, "x.csv",
               {"file 'x.csv' is written by line 1 too"});
  expect_error("output thermo\noutput thermo every 5\n", 2, 8, "thermo", {"file 'thermo.csv' is written by line 1 too"});
  expect_error("output particles_csv\noutput particles_csv file more\n", 2, 27, "more",
               {"file 'outlines.csv' is written by line 1 too"});
  expect_error("output contacts_csv file summary.json\n", 1, 26, "summary.json", {"written by every run itself"});
  expect_error("output contacts_csv file log.polydem\n", 1, 26, "log.polydem", {"written by every run itself"});
  read("output thermo\noutput thermo file thermo_b.csv\noutput vtk\noutput particles_csv\n");  // distinct: fine
}

TEST_F(CaseReader, OutputFilesMustStayInsideTheOutputDirectory) {
  expect_error("output thermo file ../../x.csv\n", 1, 20, "../../x.csv", {"'..' would write outside"});
  expect_error("probe base_pressure file /tmp/x.csv\n", 1, 26, "/tmp/x.csv", {"not an absolute path"});
  read("output thermo file tables/thermo.csv\n");  // a subdirectory of --out is inside it
}

TEST_F(CaseReader, UnknownKeyPointsAtTheKey) {
  expect_error("force hooke kn 1e5 stiffness 5", 1, 20, "stiffness",
               {"unknown key 'stiffness'", "kn, kt, restitution, damping, tangential_damping, friction"});
}

TEST_F(CaseReader, KeyWithoutValuePointsAtTheKey) {
  expect_error("force hooke kn", 1, 13, "kn", {"'kn' needs a value"});
}

TEST_F(CaseReader, RepeatedKeyPointsAtTheRepeat) {
  // The first kn is valid; the error belongs under the second one.
  expect_error("force hooke kn 1e5 kn 2e5", 1, 20, "kn", {"'kn' is given twice"});
}

TEST_F(CaseReader, MissingRequiredKeyPointsAtThePlugin) {
  expect_error("boundary box xlo 0 yhi 1", 1, 10, "box", {"boundary 'box'", "missing required key 'xhi'"});
}

TEST_F(CaseReader, FactoryParamErrorPointsAtTheValue) {
  // Two radii but one fraction: only the factory can see this; it throws ParamError("fractions").
  const std::string line =
      "source fill_region xlo 0 xhi 1 ylo 0 yhi 1 count 5 radii 0.01,0.02 fractions 1";
  expect_error(line, 1, static_cast<int>(line.size()), "1",
               {"source 'fill_region'", "'fractions' needs one value per radius (2)"});
  // A combination error names the later key's value.
  expect_error("force hooke restitution 0.5 damping 3", 1, 37, "3", {"either 'restitution' or 'damping'"});
}

TEST_F(CaseReader, FactoryErrorNamesTheKeyOnTheLine) {
  // 'xlo' defaults to 0, so xhi -1 is below it: the error names xhi, which is on the line.
  expect_error("boundary box xhi -1 yhi 1", 1, 18, "-1", {"'xhi' must be above 'xlo'"});
}

TEST_F(CaseReader, TimestepMustBePositiveNumber) {
  expect_error("timestep 0", 1, 10, "0", {"'timestep' must be > 0"});
  expect_error("timestep -1e-5", 1, 10, "-1e-5", {"must be > 0"});
  expect_error("timestep fast", 1, 10, "fast", {"expects a finite number"});
  expect_error("timestep 1e-5x", 1, 10, "1e-5x", {"expects a finite number"});
  expect_error("timestep", 1, 1, "timestep", {"needs more words", "timestep DT"});
}

TEST_F(CaseReader, ExtraWordAfterTimestep) {
  expect_error("timestep 1e-5 seconds", 1, 15, "seconds", {"unexpected word 'seconds'", "usage: timestep DT"});
}

TEST_F(CaseReader, GravityNeedsTwoNumbers) {
  expect_error("gravity -9.81", 1, 1, "gravity", {"needs more words", "gravity GX GY"});
  expect_error("gravity 0 -9.81 0", 1, 17, "0", {"unexpected word '0'"});
  expect_error("gravity 0 down", 1, 11, "down", {"expects a finite number"});
}

TEST_F(CaseReader, RunNeedsNonNegativeWholeSteps) {
  expect_error("timestep 1e-5\nrun 10.5", 2, 5, "10.5", {"expects a whole number"});
  expect_error("timestep 1e-5\nrun -3", 2, 5, "-3", {"must be >= 0"});
  expect_error("timestep 1e-5\nrun many", 2, 5, "many", {"expects a whole number"});
  expect_error("timestep 1e-5\nrun", 2, 1, "run", {"'run' needs a step count"});
}

TEST_F(CaseReader, RunUntilSettled) {
  const CaseScript s = read("timestep 1e-5\nrun 100 until settled tolerance 1e-4 hold 0.5\nrun 7\n");
  ASSERT_EQ(s.commands.size(), 3u);
  EXPECT_TRUE(s.commands[1].until_settled);
  EXPECT_DOUBLE_EQ(s.commands[1].settle_tolerance, 1e-4);
  EXPECT_DOUBLE_EQ(s.commands[1].settle_hold, 0.5);
  EXPECT_FALSE(s.commands[2].until_settled);
  expect_error("timestep 1e-5\nrun 100 until", 2, 9, "until", {"expected 'until settled'"});
  expect_error("timestep 1e-5\nrun 100 until calm", 2, 15, "calm", {"expected 'until settled'"});
  expect_error("timestep 1e-5\nrun 100 forever", 2, 9, "forever", {"unexpected word 'forever'"});
  expect_error("timestep 1e-5\nrun 100 until settled hold -1", 2, 28, "-1", {"'hold' must be >= 0"});
  expect_error("timestep 1e-5\nrun 100 until settled wait 1", 2, 23, "wait", {"unknown key 'wait'", "tolerance, hold"});
}

TEST_F(CaseReader, RunBeforeTimestep) {
  expect_error("gravity 0 -9.81\nrun 100", 2, 1, "run", {"'run' before any 'timestep'"});
}

TEST_F(CaseReader, UndefinedVariableListsDefinedOnes) {
  expect_error("variable alpha 1\nvariable beta 2\ntimestep ${dt}", 3, 10, "${dt}",
               {"undefined variable 'dt'", "defined so far: alpha, beta, gamma"}, {{"gamma", "3"}});
  expect_error("timestep ${dt}", 1, 10, "${dt}", {"defined so far: none"});
}

TEST_F(CaseReader, UnclosedVariable) {
  expect_error("variable dt 1e-5\ntimestep ${dt", 2, 10, "${dt", {"unclosed '${'"});
}

TEST_F(CaseReader, InvalidVariableName) {
  expect_error("variable 1st 5", 1, 10, "1st", {"'1st' is not a variable name"});
  expect_error("variable a-b 5", 1, 10, "a-b", {"not a variable name"});
  expect_error("variable ${x} 5", 1, 10, "${x}", {"not a variable name"});  // names are not substituted
  expect_error("variable a", 1, 1, "variable", {"needs more words"});
  expect_error("variable a 1 2", 1, 14, "2", {"unexpected word '2'"});
}

TEST_F(CaseReader, PluginWithoutLoad) {
  expect_error("plugin /some/lib.so", 1, 8, "/some/lib.so", {"expected 'plugin load PATH'"});
  expect_error("plugin", 1, 1, "plugin", {"expected 'plugin load PATH'"});
  expect_error("plugin load", 1, 1, "plugin", {"needs more words"});
}

TEST_F(CaseReader, PluginLoadOfMissingFile) {
  expect_error("plugin load /nonexistent.so", 1, 13, "/nonexistent.so", {"/nonexistent.so", "does not exist"});
}

TEST_F(CaseReader, ErrorOnLaterLineStopsBeforeAnythingRuns) {
  // A bad line 3 is reported even though line 2 is a run: the whole file is checked first.
  expect_error("timestep 1e-5\nrun 10\nforce hooke kn 0\n", 3, 16, "0", {"must be > 0"});
}

TEST_F(CaseReader, CrlfErrorDoesNotIncludeTheCarriageReturn) {
  const CaseError e = expect_error("timestep 1e-5 x\r\n", 1, 15, "x", {"unexpected word 'x'"});
  EXPECT_EQ(e.where().line_text, "timestep 1e-5 x");
}

// --- accepted input ----------------------------------------------------------------------------

TEST_F(CaseReader, CommentsAndBlankLinesIgnored) {
  const CaseScript s = read("# a case\n\n   \n\t\ntimestep 1e-5   # the step\n# run 99\nrun 10#ten\n");
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_EQ(s.commands[0].type, CommandType::Timestep);
  EXPECT_DOUBLE_EQ(s.commands[0].timestep, 1e-5);
  EXPECT_EQ(s.commands[0].where.line, 5);
  EXPECT_EQ(s.commands[0].where.column, 1);
  EXPECT_EQ(s.commands[1].type, CommandType::Run);
  EXPECT_EQ(s.commands[1].steps, 10);
  EXPECT_EQ(s.commands[1].where.line, 7);
  EXPECT_EQ(s.path, "test.case");
}

TEST_F(CaseReader, EmptyText) {
  const CaseScript s = read("");
  EXPECT_TRUE(s.commands.empty());
  EXPECT_EQ(s.total_steps(), 0);
}

TEST_F(CaseReader, CrlfLineEndsAccepted) {
  const CaseScript s = read("timestep 2e-5\r\ngravity 0 -9.81\r\n\r\nforce hooke kn 1e5\r\nrun 5\r\n");
  ASSERT_EQ(s.commands.size(), 4u);
  EXPECT_DOUBLE_EQ(s.commands[0].timestep, 2e-5);
  EXPECT_DOUBLE_EQ(s.commands[1].gravity.y(), -9.81);
  EXPECT_EQ(s.commands[2].type, CommandType::Stage);
  EXPECT_EQ(s.commands[3].steps, 5);
}

TEST_F(CaseReader, GravityAndTimestepValues) {
  const CaseScript s = read("gravity 1.5 -9.81\ntimestep 3e-6\n");
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_EQ(s.commands[0].type, CommandType::Gravity);
  EXPECT_DOUBLE_EQ(s.commands[0].gravity.x(), 1.5);
  EXPECT_DOUBLE_EQ(s.commands[0].gravity.y(), -9.81);
  EXPECT_DOUBLE_EQ(s.commands[1].timestep, 3e-6);
}

TEST_F(CaseReader, VariablesSubstituted) {
  const CaseScript s = read(
      "variable dt 2e-5\nvariable n 7\nvariable k 3e5\nvariable big 1${n}\n"
      "timestep ${dt}\nforce hooke kn ${k}\nrun ${n}\nrun ${big}\nrun ${n}${n}\n");
  ASSERT_EQ(s.commands.size(), 5u);
  EXPECT_DOUBLE_EQ(s.commands[0].timestep, 2e-5);
  EXPECT_EQ(s.commands[2].steps, 7);
  EXPECT_EQ(s.commands[3].steps, 17);  // a variable inside a word, defined from another
  EXPECT_EQ(s.commands[4].steps, 77);
  EXPECT_EQ(s.variables.at("big"), "17");
  // A variable line may redefine a name; later lines see the new value.
  const CaseScript t = read("variable n 3\ntimestep 1e-5\nrun ${n}\nvariable n 4\nrun ${n}\n");
  EXPECT_EQ(t.commands[1].steps, 3);
  EXPECT_EQ(t.commands[2].steps, 4);
  EXPECT_EQ(t.variables.at("n"), "4");
}

TEST_F(CaseReader, CommandLineVariablesWin) {
  const CaseScript s = read("variable dt 2e-5\nvariable steps 10\ntimestep ${dt}\nrun ${steps}\n",
                            {{"dt", "4e-5"}, {"seed", "3"}});
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_DOUBLE_EQ(s.commands[0].timestep, 4e-5);
  EXPECT_EQ(s.commands[1].steps, 10);
  // The final table holds both: file values where the command line is silent, else the command line.
  const std::map<std::string, std::string> expected = {{"dt", "4e-5"}, {"steps", "10"}, {"seed", "3"}};
  EXPECT_EQ(s.variables, expected);
}

TEST_F(CaseReader, TotalStepsSumsRuns) {
  const CaseScript s = read("timestep 1e-5\nrun 10\ngravity 0 -1\nrun 0\nrun 250\nrun 40\n");
  EXPECT_EQ(s.total_steps(), 300);
}

TEST_F(CaseReader, StageCommandsCarryTheirPlugin) {
  const CaseScript s = read(
      "timestep 1e-5\nforce hooke kn 2e5 friction 0.3\n"
      "source fill_region xlo 0 xhi 1 ylo 0 yhi 1 count 4 radii 0.01,0.02 fractions 1,3\n"
      "output thermo every 10\noutput thermo every 20 file b.csv\n");
  ASSERT_EQ(s.commands.size(), 5u);
  const StageKind kinds[] = {StageKind::Force, StageKind::Source, StageKind::Output, StageKind::Output};
  const char* names[] = {"hooke", "fill_region", "thermo", "thermo"};
  for (int k = 0; k < 4; ++k) {
    const Command& c = s.commands[k + 1];
    SCOPED_TRACE(names[k]);
    EXPECT_EQ(c.type, CommandType::Stage);
    EXPECT_EQ(c.plugin, &registry.get(kinds[k], names[k]));
    EXPECT_NE(c.stage, nullptr);  // built while reading
    EXPECT_EQ(c.where.line, k + 2);
    EXPECT_EQ(c.where.column, 1);
  }
}

TEST_F(CaseReader, ReadCaseFileMissingPath) {
  const std::string path = "/nonexistent/dir/heap.case";
  try {
    read_case_file(path, {}, registry);
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    EXPECT_TRUE(contains(e.what(), path)) << e.what();
    EXPECT_TRUE(contains(e.what(), "no such case file")) << e.what();
    EXPECT_EQ(e.where().file, path);
  }
}

TEST_F(CaseReader, ReadCaseFileOfADirectory) {
  // std::ifstream opens a directory without error on Linux; the reader must still refuse it.
  const std::string dir = test::temp_dir("case-dir");
  try {
    read_case_file(dir, {}, registry);
    ADD_FAILURE() << "a directory was read as a case file";
  } catch (const CaseError& e) {
    EXPECT_TRUE(contains(e.what(), dir)) << e.what();
    EXPECT_TRUE(contains(e.what(), "cannot read the case file")) << e.what();
  }
}

TEST_F(CaseReader, LoadingAPluginLibraryTwiceIsANoOpWithANote) {
  // Once by its path and once through a symlink: the same file, so the second line does nothing.
  const std::string dir = test::temp_dir("case-plugin-twice");
  ASSERT_EQ(symlink(POLYDEM_EXAMPLE_PLUGIN, (dir + "/again.so").c_str()), 0);
  read("plugin load " + std::string(POLYDEM_EXAMPLE_PLUGIN) + "\nplugin load " + dir +
       "/again.so\noutput center_of_mass every 5\n");
  const std::vector<std::string> notes = registry.take_warnings();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(contains(notes[0], "test.case:2: plugin library '" + dir + "/again.so' is loaded already")) << notes[0];
}

TEST_F(CaseReader, ReadCaseFileNamesTheFileAndResolvesPluginsBesideIt) {
  // A relative `plugin load` path that does not exist from the current directory is looked up
  // next to the case file.
  const std::string dir = test::temp_dir("case-file");
  const std::string lib_name = "libcase_reader_test_plugin.so";
  ASSERT_EQ(symlink(POLYDEM_EXAMPLE_PLUGIN, (dir + "/" + lib_name).c_str()), 0);
  const std::string path = dir + "/fall.case";
  std::ofstream(path) << "plugin load " << lib_name << "\ntimestep 1e-5\noutput center_of_mass every 5\nrun 1 2\n";
  try {
    read_case_file(path, {}, registry);
    ADD_FAILURE() << "no error for the extra word on line 4";
  } catch (const CaseError& e) {
    EXPECT_TRUE(contains(e.what(), path + ":4:7:")) << e.what();
  }
  const PluginInfo* p = registry.find(StageKind::Output, "center_of_mass");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->origin, dir + "/" + lib_name);
}

}  // namespace
}  // namespace polydem

namespace polydem {
namespace {

// A count that cannot fit in memory is refused when the case is read, pointing at the count,
// before any particle is made (the estimate is an upper bound, so real cases pass).
TEST(CaseReaderLimits, RefusesACountThatCannotFitInMemory) {
  Registry registry;
  register_builtin_plugins(registry);
  const std::string line = "source fill_region xlo 0 xhi 1000 ylo 0 yhi 1000 count 100000000 radii 0.01";
  try {
    read_case_text(line + "\n", "big.case", {}, registry);
    ADD_FAILURE() << "accepted 1e8 particles";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("GiB"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().column, static_cast<int>(line.find("100000000")) + 1) << e.what();
  }
  EXPECT_NO_THROW(read_case_text("source fill_region xlo 0 xhi 1 ylo 0 yhi 1 count 100000 radii 0.001\n", "ok.case",
                                 {}, registry));
}

}  // namespace
}  // namespace polydem
