// controlDict reading: values, defaults, and the exact problems reported for bad input.
#include <gtest/gtest.h>

#include "io/case/ControlDict.hpp"

namespace mlpgr::io {
namespace {

ControlConfig readText(const std::string& text, Diagnostics& diagnostics) {
  static std::vector<Dictionary> keepAlive;  // config.functions points into the dictionary
  keepAlive.push_back(Dictionary::fromString(text, "system/controlDict"));
  return ControlConfig::read(keepAlive.back(), diagnostics);
}

bool anyErrorContains(const Diagnostics& d, const std::string& text) {
  for (const auto& m : d.errors())
    if (m.text.find(text) != std::string::npos) return true;
  return false;
}

TEST(ControlDict, ReadsValuesAndDefaults) {
  Diagnostics d;
  const auto c = readText(
      "endTime 2; deltaT 0.01; writeInterval 0.1; writeControl adjustableRunTime;\n"
      "adjustTimeStep yes; maxCo 0.3; purgeWrite 4; writeFormat ascii;\n"
      "functions { a { type x; } }\n",
      d);
  EXPECT_FALSE(d.hasErrors()) << d.format();
  EXPECT_EQ(c.endTime, 2.0);
  EXPECT_EQ(c.deltaT, 0.01);
  EXPECT_EQ(c.writeControl, WriteControl::AdjustableRunTime);
  EXPECT_TRUE(c.adjustTimeStep);
  EXPECT_EQ(c.maxCo, 0.3);
  EXPECT_EQ(c.purgeWrite, 4);
  EXPECT_EQ(c.writeFormat, vtk::Format::Ascii);
  ASSERT_NE(c.functions, nullptr);
  EXPECT_TRUE(c.functions->found("a"));
  // Defaults of the declaration.
  EXPECT_EQ(c.startFrom, StartFrom::LatestTime);
  EXPECT_EQ(c.stopAt, StopAt::EndTime);
  EXPECT_EQ(c.timePrecision, 6);
  EXPECT_TRUE(c.runTimeModifiable);
  bool startFromIsDefault = false;
  for (const auto& s : c.settings)
    if (s.key == "startFrom") startFromIsDefault = s.isDefault;
  EXPECT_TRUE(startFromIsDefault);
}

TEST(ControlDict, ReportsEveryProblemAtOnce) {
  Diagnostics d;
  readText("endTime 1;\ndeltaT -0.01;\nwriteIntervall 0.1;\nstopAt endtime;\ntimePrecision 30;\n", d);
  EXPECT_TRUE(anyErrorContains(d, "system/controlDict:3: unknown key 'writeIntervall'")) << d.format();
  EXPECT_TRUE(anyErrorContains(d, "did you mean 'writeInterval'?")) << d.format();
  EXPECT_TRUE(anyErrorContains(d, "missing required key 'writeInterval'")) << d.format();
  EXPECT_TRUE(anyErrorContains(d, "system/controlDict:2:")) << d.format();    // deltaT <= 0
  EXPECT_TRUE(anyErrorContains(d, "system/controlDict:4:")) << d.format();    // bad stopAt choice
  EXPECT_TRUE(anyErrorContains(d, "did you mean 'endTime'?")) << d.format();  // endtime -> endTime
  EXPECT_TRUE(anyErrorContains(d, "system/controlDict:5:")) << d.format();    // timePrecision > 17
  EXPECT_GE(d.errors().size(), 5u);
}

TEST(ControlDict, TimeStepWriteIntervalMustBeWholeSteps) {
  Diagnostics d;
  readText("endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 2.5;", d);
  EXPECT_TRUE(anyErrorContains(d, "whole number of steps")) << d.format();
}

TEST(ControlDict, SchemaIsRegistered) {
  EXPECT_EQ(SchemaRegistry::instance().find("controlDict"), &controlDictSchema());
  EXPECT_EQ(controlDictSchema().file, "system/controlDict");
}

}  // namespace
}  // namespace mlpgr::io
