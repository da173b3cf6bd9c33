// ParamSet::parse: every type, defaults, optional keys, bounds and every error a case line can
// make. The case reader points at words using ParamError::key and at_value, so those are
// checked as carefully as the messages.
#include "core/params.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace polydem {
namespace {

// A spec list covering every type, with defaults, one required key and bounds.
std::vector<ParamSpec> specs() {
  return {
      {"k", ParamType::Real, "1.5", "N/m", "stiffness", {}, 0.0, std::nullopt, true},  // > 0
      {"n", ParamType::Integer, "10", "", "count", {}, 1.0, 100.0},                     // 1..100
      {"file", ParamType::Text, "out.csv", "", "file name", {}, {}, {}},
      {"mode", ParamType::Choice, "fast", "", "mode", {"fast", "slow"}, {}, {}},
      {"walls", ParamType::Flag, "yes", "", "walls", {}, {}, {}},
      {"radii", ParamType::RealList, "0.01", "m", "radii", {}, 0.0, {}, true},
      {"extra", ParamType::Real, "", "m", "optional, no default", {}, {}, {}},
      {"depth", ParamType::Real, std::nullopt, "m", "required depth", {}, {}, 2.0},  // <= 2
  };
}

ParamSet parse(const std::vector<std::string>& words) { return ParamSet::parse(specs(), words); }

// Runs `f`, expects a ParamError and returns it for inspection.
ParamError expect_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParamError thrown";
  return ParamError("<none>", "<none>");
}

ParamError parse_error(const std::vector<std::string>& words) {
  return expect_error([&] { parse(words); });
}

TEST(ParamSet, ParsesEveryType) {
  const ParamSet p = parse({"k", "2.5e3", "n", "42", "file", "a.csv", "mode", "slow", "walls", "no",
                            "radii", "0.01,0.02,3e-2", "extra", "-7", "depth", "0.5"});
  EXPECT_DOUBLE_EQ(p.real("k"), 2.5e3);
  EXPECT_EQ(p.integer("n"), 42);
  EXPECT_EQ(p.text("file"), "a.csv");
  EXPECT_EQ(p.text("mode"), "slow");  // Choice is read as text
  EXPECT_FALSE(p.flag("walls"));
  EXPECT_EQ(p.reals("radii"), (std::vector<double>{0.01, 0.02, 0.03}));
  EXPECT_DOUBLE_EQ(p.real("extra"), -7);
  EXPECT_DOUBLE_EQ(p.real("depth"), 0.5);
}

TEST(ParamSet, FlagAcceptsYesNoOnOff) {
  for (const char* word : {"yes", "on", "true"}) EXPECT_TRUE(parse({"depth", "1", "walls", word}).flag("walls")) << word;
  for (const char* word : {"no", "off", "false"}) EXPECT_FALSE(parse({"depth", "1", "walls", word}).flag("walls")) << word;
  const ParamError e = parse_error({"depth", "1", "walls", "maybe"});
  EXPECT_EQ(e.key, "walls");
  EXPECT_TRUE(e.at_value);
}

TEST(ParamSet, SingleElementRealList) {
  EXPECT_EQ(parse({"depth", "1", "radii", "0.5"}).reals("radii"), (std::vector<double>{0.5}));
}

TEST(ParamSet, RealListRejectsEmptyAndBadElements) {
  for (const char* word : {"0.01,", ",0.01", "0.01,,0.02", "0.01,x", "0.01,-0.02", "0.01,0"}) {
    const ParamError e = parse_error({"depth", "1", "radii", word});
    EXPECT_EQ(e.key, "radii") << word;
    EXPECT_TRUE(e.at_value) << word;
  }
}

TEST(ParamSet, DefaultsApplied) {
  const ParamSet p = parse({"depth", "1"});
  EXPECT_DOUBLE_EQ(p.real("k"), 1.5);
  EXPECT_EQ(p.integer("n"), 10);
  EXPECT_EQ(p.text("file"), "out.csv");
  EXPECT_EQ(p.text("mode"), "fast");
  EXPECT_TRUE(p.flag("walls"));
  EXPECT_EQ(p.reals("radii"), (std::vector<double>{0.01}));
  EXPECT_TRUE(p.has("k"));
}

TEST(ParamSet, OptionalWithoutDefaultIsAbsent) {
  const ParamSet p = parse({"depth", "1"});
  EXPECT_FALSE(p.has("extra"));
  EXPECT_FALSE(p.given("extra"));
  EXPECT_THROW(p.real("extra"), ParamError);  // reading it is an error, not a zero
}

TEST(ParamSet, GivenOnlyWhenInTheWords) {
  // A word equal to the default still counts as given (keys that exclude each other rely on it).
  const ParamSet p = parse({"depth", "1", "k", "1.5"});
  EXPECT_TRUE(p.given("k"));
  EXPECT_TRUE(p.given("depth"));
  EXPECT_FALSE(p.given("n"));  // defaulted
  EXPECT_TRUE(p.has("n"));
  EXPECT_FALSE(p.given("no_such_key"));
}

TEST(ParamSet, NoWordsAndNoSpecs) {
  const ParamSet p = ParamSet::parse({}, {});
  EXPECT_FALSE(p.has("k"));
}

TEST(ParamSet, MinExclusiveRejectsTheBound) {
  const ParamError e = parse_error({"depth", "1", "k", "0"});
  EXPECT_EQ(e.key, "k");
  EXPECT_TRUE(e.at_value);
  EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  EXPECT_EQ(parse_error({"depth", "1", "k", "-1"}).key, "k");
  EXPECT_DOUBLE_EQ(parse({"depth", "1", "k", "1e-300"}).real("k"), 1e-300);
}

TEST(ParamSet, MinInclusiveAcceptsTheBound) {
  EXPECT_EQ(parse({"depth", "1", "n", "1"}).integer("n"), 1);
  const ParamError e = parse_error({"depth", "1", "n", "0"});
  EXPECT_EQ(e.key, "n");
  EXPECT_TRUE(e.at_value);
  EXPECT_NE(std::string(e.what()).find(">= 1"), std::string::npos) << e.what();
}

TEST(ParamSet, MaxIsInclusive) {
  EXPECT_EQ(parse({"depth", "1", "n", "100"}).integer("n"), 100);
  EXPECT_EQ(parse_error({"depth", "1", "n", "101"}).key, "n");
  EXPECT_DOUBLE_EQ(parse({"depth", "2"}).real("depth"), 2.0);
  const ParamError e = parse_error({"depth", "2.0001"});
  EXPECT_EQ(e.key, "depth");
  EXPECT_NE(std::string(e.what()).find("<= 2"), std::string::npos) << e.what();
}

TEST(ParamSet, UnknownKeyListsValidKeys) {
  const ParamError e = parse_error({"depth", "1", "stiffness", "3"});
  EXPECT_EQ(e.key, "stiffness");
  EXPECT_FALSE(e.at_value);  // the key is wrong, not its value
  const std::string what = e.what();
  EXPECT_NE(what.find("stiffness"), std::string::npos) << what;
  for (const auto& s : specs()) EXPECT_NE(what.find(s.name), std::string::npos) << s.name << " in " << what;
}

TEST(ParamSet, UnknownKeyWithNoSpecs) {
  const ParamError e = expect_error([] { ParamSet::parse({}, {"a", "1"}); });
  EXPECT_EQ(e.key, "a");
  EXPECT_FALSE(e.at_value);
  EXPECT_NE(std::string(e.what()).find("no keys"), std::string::npos) << e.what();
}

TEST(ParamSet, KeyGivenTwice) {
  const ParamError e = parse_error({"depth", "1", "k", "2", "k", "3"});
  EXPECT_EQ(e.key, "k");
  EXPECT_FALSE(e.at_value);
  EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
}

TEST(ParamSet, KeyWithoutValue) {
  const ParamError e = parse_error({"depth", "1", "k"});
  EXPECT_EQ(e.key, "k");
  EXPECT_FALSE(e.at_value);
  EXPECT_NE(std::string(e.what()).find("needs a value"), std::string::npos) << e.what();
}

TEST(ParamSet, MissingRequiredKey) {
  const ParamError e = parse_error({"k", "2"});
  EXPECT_EQ(e.key, "");  // the line as a whole is at fault
  const std::string what = e.what();
  EXPECT_NE(what.find("missing required key 'depth'"), std::string::npos) << what;
}

TEST(ParamSet, NonNumericReal) {
  for (const char* word : {"1e5x", "abc", "", "1,2", "nan", "inf", "1e999"}) {
    const ParamError e = parse_error({"depth", "1", "k", word});
    EXPECT_EQ(e.key, "k") << word;
    EXPECT_TRUE(e.at_value) << word;
    EXPECT_NE(std::string(e.what()).find("finite number"), std::string::npos) << e.what();
  }
}

TEST(ParamSet, IntegerRejectsFractionsAndText) {
  for (const char* word : {"3.5", "3e2", "ten", "", "5x"}) {
    const ParamError e = parse_error({"depth", "1", "n", word});
    EXPECT_EQ(e.key, "n") << word;
    EXPECT_TRUE(e.at_value) << word;
    EXPECT_NE(std::string(e.what()).find("whole number"), std::string::npos) << e.what();
  }
}

TEST(ParamSet, ChoiceRejectsOthersAndListsChoices) {
  const ParamError e = parse_error({"depth", "1", "mode", "medium"});
  EXPECT_EQ(e.key, "mode");
  EXPECT_TRUE(e.at_value);
  const std::string what = e.what();
  EXPECT_NE(what.find("fast, slow"), std::string::npos) << what;
  EXPECT_NE(what.find("medium"), std::string::npos) << what;
}

TEST(ParamSet, ReadingWithTheWrongTypeIsALogicError) {
  const ParamSet p = parse({"depth", "1"});
  EXPECT_THROW(p.integer("k"), std::logic_error);
  EXPECT_THROW(p.flag("file"), std::logic_error);
  EXPECT_THROW(p.text("n"), std::logic_error);
}

TEST(ParseReal, ChecksBoundsOfOneWord) {
  const ParamSpec spec{"dt", ParamType::Real, std::nullopt, "s", "", {}, 0.0, 1.0, true};
  EXPECT_DOUBLE_EQ(parse_real(spec, "0.25"), 0.25);
  EXPECT_DOUBLE_EQ(parse_real(spec, "1"), 1.0);
  EXPECT_THROW(parse_real(spec, "0"), ParamError);
  EXPECT_THROW(parse_real(spec, "1.5"), ParamError);
  EXPECT_THROW(parse_real(spec, " "), ParamError);
}

TEST(ParseInteger, ChecksBoundsAndRange) {
  const ParamSpec spec{"steps", ParamType::Integer, std::nullopt, "", "", {}, 0.0, std::nullopt};
  EXPECT_EQ(parse_integer(spec, "0"), 0);
  EXPECT_EQ(parse_integer(spec, "123456789012"), 123456789012LL);
  EXPECT_THROW(parse_integer(spec, "-1"), ParamError);
  EXPECT_THROW(parse_integer(spec, "99999999999999999999999"), ParamError);  // out of range
}

}  // namespace
}  // namespace polydem
