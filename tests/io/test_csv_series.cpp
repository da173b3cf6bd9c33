// A series resumed from a checkpoint ends as the series written in one go: rows the cut-off
// run wrote after the checkpoint go, and the resumed run appends after the checkpoint's row.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/state_stream.hpp"
#include "io/csv_series.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvSeries, ResumedSeriesEqualsTheOneWrittenInOneGo) {
  const std::string straight = test::temp_dir("csv-straight"), cut = test::temp_dir("csv-cut");
  {
    CsvSeries s("t.csv", "step,x");
    for (int k = 0; k < 10; ++k) s.write(straight, std::to_string(k) + ",0." + std::to_string(k));
  }
  StateWriter at_4;
  {
    CsvSeries s("t.csv", "step,x");
    for (int k = 0; k < 10; ++k) {
      s.write(cut, std::to_string(k) + ",0." + std::to_string(k));
      if (k == 4) s.save_state(at_4);
      if (k == 7) break;  // killed after row 7
    }
  }
  CsvSeries resumed("t.csv", "step,x");
  StateReader in(at_4.bytes(), "test");
  resumed.load_state(in, cut);
  EXPECT_EQ(slurp(cut + "/t.csv"), slurp(straight + "/t.csv").substr(0, slurp(cut + "/t.csv").size()));
  EXPECT_EQ(slurp(cut + "/t.csv").find("5,"), std::string::npos) << "rows after the checkpoint are gone";
  for (int k = 5; k < 10; ++k) resumed.write(cut, std::to_string(k) + ",0." + std::to_string(k));
  EXPECT_EQ(slurp(cut + "/t.csv"), slurp(straight + "/t.csv"));
}

TEST(CsvSeries, AFileShorterThanTheCheckpointIsAnError) {
  const std::string dir = test::temp_dir("csv-short");
  StateWriter state;
  {
    CsvSeries s("t.csv", "step");
    s.write(dir, "1");
    s.save_state(state);
  }
  std::ofstream(dir + "/t.csv") << "";
  CsvSeries resumed("t.csv", "step");
  StateReader in(state.bytes(), "test");
  EXPECT_THROW(resumed.load_state(in, dir), std::runtime_error);
}

}  // namespace
}  // namespace polydem
