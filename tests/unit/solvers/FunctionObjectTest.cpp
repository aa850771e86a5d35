// Function object selection, the unused-entry check and the per-step log line, in-process.
#include <gtest/gtest.h>

#include "io/dictionary/Dictionary.hpp"
#include "solvers/CaseSetup.hpp"
#include "solvers/FunctionObject.hpp"
#include "solvers/RunLoop.hpp"

namespace mlpgr::solvers {
namespace {

bool anyErrorContains(const io::Diagnostics& d, const std::string& text) {
  for (const auto& m : d.errors())
    if (m.text.find(text) != std::string::npos) return true;
  return false;
}

/// A function object type registered by the test, to show that the registry is open.
class Counter : public FunctionObject {
 public:
  explicit Counter(int* executed) : executed_(executed) {}
  std::string name() const override { return "counter"; }
  void execute(const StepInfo&) override { ++*executed_; }
  void write(const std::string&) override {}

 private:
  int* executed_;
};

TEST(FunctionObjects, RegistryCreatesRegisteredTypesAndRejectsUnknownOnes) {
  static int executed = 0;
  static const io::DictSchema schema{"functionObject::testCounter", "", "", {functionObjectTypeKey()}};
  FunctionObjectRegistry::instance().add(
      {"testCounter", &schema, [](const std::string&, io::DictReader&, const FunctionObjectContext&) {
         return std::unique_ptr<FunctionObject>(new Counter(&executed));
       }});
  const auto functions = io::Dictionary::fromString(
      "a { type testCounter; }\nb { type runStatistcs; }\nc { notype 1; }\nd { type testCounter; extra 1; "
      "}\n",
      "system/controlDict");
  io::Diagnostics d;
  auto objects = createFunctionObjects(&functions, FunctionObjectContext{}, d);
  EXPECT_EQ(objects.size(), 2u);  // a and d (d with an error for its unknown entry)
  EXPECT_TRUE(anyErrorContains(d,
                               "system/controlDict:2: unknown function object type 'runStatistcs'; valid "
                               "types: forces, probes, runStatistics, testCounter, waveGauges; did you mean "
                               "'runStatistics'?"))
      << d.format();
  EXPECT_TRUE(anyErrorContains(d, "system/controlDict:3: function object 'c' has no 'type' entry"))
      << d.format();
  EXPECT_TRUE(anyErrorContains(d, "unknown key 'extra'")) << d.format();
  objects.front()->execute(StepInfo{});
  EXPECT_EQ(executed, 1);
  EXPECT_TRUE(functions.unusedEntries().empty());
}

TEST(UnusedEntries, NestedEntryNobodyReadIsAnErrorWithPositionAndSuggestion) {
  const auto dict = io::Dictionary::fromString("solver\n{\n    tolerance 1e-6;\n    tolerence 1e-8;\n}\n",
                                               "system/fvSolution");
  dict.findDict("solver")->findEntry("tolerance")->used = true;
  dict.findEntry("solver")->used = true;
  io::Diagnostics d;
  reportUnusedEntries(dict, d);
  ASSERT_EQ(d.errors().size(), 1u) << d.format();
  EXPECT_EQ(
      d.errors().front().text,
      "system/fvSolution:4: entry 'solver/tolerence' is not used by anything; did you mean 'tolerance'?");
}

TEST(StepLog, ExecutionTimeLine) {
  // 12.3 s so far, 45 % done: 12.3 * 0.55 / 0.45 = 15.03 s left -> 00:00:15.
  EXPECT_EQ(executionTimeLine(12.3, 0.12, 35294, 0.45),
            "ExecutionTime = 12.3 s  step 0.12 s  3.4 us/particle-step  45.0 %  ETA 00:00:15");
  EXPECT_EQ(executionTimeLine(1.0, 0.5, 0, -1.0), "ExecutionTime = 1 s  step 0.5 s  ETA -");
  EXPECT_EQ(formatClock(3 * 3600 + 25 * 60 + 7.4), "03:25:07");
}

}  // namespace
}  // namespace mlpgr::solvers
