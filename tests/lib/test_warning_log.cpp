// The warning log: distinct warnings once, counted per occasion, first occasion kept, logs of several models merged.
#include <gtest/gtest.h>

#include "lib/warning_log.h"

namespace edrive {
namespace {

TEST(WarningLog, CountsEachWarningOncePerOccasionAndKeepsTheFirst) {
  WarningLog log;
  log.report("m.a", "ignored: the log does not listen");
  log.listen(true);
  log.report("m.a", "too hot", "T = 1");
  log.report("m.a", "too hot", "T = 2");  // the same evaluation reports twice: one occurrence
  log.report("m.b", "too hot", "T = 3");  // another source: another warning
  log.count_occasion(Occasion::OperatingPoint, "p1");
  log.count_occasion(Occasion::OperatingPoint, "p2");  // nothing reported there
  log.report("m.a", "too hot", "T = 4");
  log.count_occasion(Occasion::OperatingPoint, "p3");
  log.listen(false);
  ASSERT_EQ(log.entries().size(), 2u);
  EXPECT_EQ(log.occasions(Occasion::OperatingPoint), 3);
  EXPECT_EQ(log.occasions(Occasion::OutputTime), 0);
  const WarningEntry& a = log.entries()[0];
  EXPECT_EQ(a.source, "m.a");
  EXPECT_EQ(a.count, 2);
  EXPECT_EQ(a.first, "p1: T = 1");
  EXPECT_EQ(log.entries()[1].count, 1);
  EXPECT_EQ(warning_lines(log)[0], "warning (at 2 of 3 operating points, first at p1: T = 1): m.a: too hot");
}

TEST(WarningLog, MergeAddsCountsAndOccasionsPerKind) {
  WarningLog map40, map80, run;
  map40.listen(true);
  map80.listen(true);
  map40.report("bench.c", "Re high", "Re = 4e4");
  map40.count_occasion(Occasion::OperatingPoint, "40 degC");
  map40.count_occasion(Occasion::OperatingPoint, "40 degC b");
  map80.report("bench.c", "Re high", "Re = 1e5");
  map80.count_occasion(Occasion::OperatingPoint, "80 degC");
  map80.report("car.c", "Re high");
  map80.count_occasion(Occasion::OutputTime, "t = 2 s");
  run.merge(map40);
  run.merge(map80);
  ASSERT_EQ(run.entries().size(), 2u);
  EXPECT_EQ(run.entries()[0].count, 2);
  EXPECT_EQ(run.entries()[0].first, "40 degC: Re = 4e4");  // the first log's first
  EXPECT_EQ(run.occasions(Occasion::OperatingPoint), 3);
  EXPECT_EQ(run.occasions(Occasion::OutputTime), 1);
  EXPECT_EQ(warning_lines(run)[1], "warning (at 1 of 1 output times, first at t = 2 s): car.c: Re high");
  run.clear();
  EXPECT_TRUE(run.entries().empty());
  EXPECT_EQ(run.occasions(Occasion::OperatingPoint), 0);
}

}  // namespace
}  // namespace edrive
