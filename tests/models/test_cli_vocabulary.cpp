// One vocabulary for every command (README "Command line"): --quiet everywhere, the shared option names, and the
// old spellings kept as deprecated aliases (same value, hidden from --help, a note on stderr).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/test_support.h"

namespace {

using edrive::test::CliRun;
using edrive::test::run_cli;

const std::vector<std::string> kCommands{"chain",    "map",         "compare",         "calibrate",  "demo",
                                         "example",  "diagnose",    "synthesize",      "thermal",    "bench-programme",
                                         "loss-table", "cycle",     "identify",        "synthesize-run"};

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CliVocabulary, EveryCommandAcceptsQuiet) {
  for (const auto& c : kCommands) {
    const CliRun r = run_cli(c + " --help");
    EXPECT_EQ(r.code, 0) << c << ": " << r.output;
    EXPECT_NE(r.output.find("--quiet"), std::string::npos) << c << ": " << r.output;
  }
}

TEST(CliVocabulary, QuietSilencesACommandWithoutAShortReport) {
  const CliRun loud = run_cli("example --list");
  EXPECT_EQ(loud.code, 0) << loud.output;
  EXPECT_NE(loud.output.find("CoupledClutches"), std::string::npos) << loud.output;
  const CliRun quiet = run_cli("example --list --quiet");
  EXPECT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_EQ(quiet.output, "");
  const std::string out = ::testing::TempDir() + "quiet_chain.csv";
  const CliRun chain = run_cli("chain --n 2 --stop 0.05 --quiet --out " + out);
  EXPECT_EQ(chain.code, 0) << chain.output;
  EXPECT_EQ(chain.output, "");
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(CliVocabulary, QuietStillReportsErrors) {
  const CliRun r = run_cli("example NoSuchExample --out x.csv --quiet");
  edrive::test::expect_cli_error(r, {"NoSuchExample"});
}

TEST(CliVocabulary, SharedNamesReplaceTheOldSpellings) {
  const std::string run = temp_file("vocab_no_oil.csv", "time_s,input_torque_Nm,output_speed_rpm\n0,10,100\n5,10,100\n");
  const CliRun now = run_cli("diagnose --runs " + run + " --noise-K 0.4 --effect windage_w3");
  edrive::test::expect_cli_error(now, {"oil_temp_C"});
  EXPECT_EQ(now.output.find("deprecated"), std::string::npos) << now.output;
  const CliRun old = run_cli("diagnose --runs " + run + " --sigma-K 0.4 --effects windage_w3 --csv x.csv");
  edrive::test::expect_cli_error(old, {"oil_temp_C", "edrive: note: --sigma-K is deprecated, use --noise-K",
                                       "edrive: note: --effects is deprecated, use --effect",
                                       "edrive: note: --csv is deprecated, use --out"});
}

TEST(CliVocabulary, DeprecatedSpellingsAreHiddenFromHelp) {
  const CliRun diag = run_cli("diagnose --help");
  EXPECT_NE(diag.output.find("--noise-K"), std::string::npos) << diag.output;
  for (const std::string old : {"--sigma-K", "--effects", "--csv"})
    EXPECT_EQ(diag.output.find(old), std::string::npos) << old << " in: " << diag.output;
  const CliRun id = run_cli("identify --help");
  EXPECT_NE(id.output.find("--noise-K"), std::string::npos) << id.output;
  EXPECT_EQ(id.output.find("--sigma "), std::string::npos) << id.output;
  const CliRun sr = run_cli("synthesize-run --help");
  EXPECT_NE(sr.output.find("--noise-K"), std::string::npos) << sr.output;
  EXPECT_EQ(sr.output.find("--noise "), std::string::npos) << sr.output;
}

TEST(CliVocabulary, BadNoiseValueNamesTheOptionUnderBothSpellings) {
  edrive::test::expect_cli_error(run_cli("identify --runs a.csv --noise-K -1"), {"--noise-K: ", "-1"});
  edrive::test::expect_cli_error(run_cli("identify --runs a.csv --sigma -1"), {"--sigma: ", "-1"});
  edrive::test::expect_cli_error(run_cli("synthesize-run --out x.csv --noise -1"), {"--noise: ", "-1"});
  edrive::test::expect_cli_error(run_cli("diagnose --runs a.csv --sigma-K abc"), {"--sigma-K: 'abc'"});
  edrive::test::expect_cli_error(run_cli("diagnose --runs a.csv --noise-K abc"), {"--noise-K", "abc"});
  edrive::test::expect_cli_error(run_cli("synthesize-run --out x.csv --noise-K -1"), {"--noise-K: ", "-1"});
}

// The generators write a --json summary like the other commands: what was hidden or true, the seed, the noise.
TEST(CliVocabulary, GeneratorsWriteAJsonSummary) {
  const std::string dir = ::testing::TempDir();
  const CliRun syn = run_cli("synthesize --effect windage_w3=1.5 --seed 3 --temps 40 --quiet --out " + dir + "v_syn.csv --json " +
                             dir + "v_syn.json");
  ASSERT_EQ(syn.code, 0) << syn.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir + "v_syn.json"));
  EXPECT_EQ(s["command"], "synthesize");
  EXPECT_EQ(s["hidden_effects"]["windage_w3"], 1.5);
  EXPECT_EQ(s["seed"], 3);
  std::ifstream csv(dir + "v_syn.csv");
  int rows = -1;  // the header
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(s["points"], rows);
  EXPECT_TRUE(s["warnings"].is_array());

  const CliRun run = run_cli("synthesize-run --cycles 1 --seed 4 --noise-K 0.3 --out " + dir + "v_run.csv --json " + dir + "v_run.json");
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json r = nlohmann::json::parse(std::ifstream(dir + "v_run.json"));
  EXPECT_EQ(r["command"], "synthesize-run");
  EXPECT_EQ(r["noise_K"], 0.3);
  EXPECT_EQ(r["seed"], 4);
  EXPECT_EQ(r["duration_s"], 1700.0);  // one cycle of the bundled programme
}

}  // namespace
