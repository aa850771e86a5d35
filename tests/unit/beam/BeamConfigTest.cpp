// Reading constant/structureProperties: values, derived EI and m, validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "beam/BeamConfig.hpp"
#include "core/Error.hpp"

namespace mlpgr::beam {
namespace {

// The Sec. 5.4 plate of the paper (Kimmoun et al.): 1 m high, 4 mm thick, clamped at the bed and
// pinned at 0.88 m.
const char* const validText = R"(
plates
{
    kimmoun
    {
        patch       plate;
        base        (14.5 0);
        direction   (0 2);
        length      1;
        thickness   0.004;
        E           3.25e9;
        rho         1190;
        stiffness   plateStrip;
        nu          0.4;
        supports    ( { type clamped; position 0; } { type pinned; position 0.88; } );
        faces       both;
        load        dynamicPressure;
        alpha       -0.1;
    }
}
)";

struct ReadResult {
  StructureConfig config;
  io::Diagnostics diagnostics;
  std::vector<io::EffectiveSetting> settings;
};

ReadResult read(const std::string& text) {
  ReadResult r;
  const io::Dictionary dict = io::Dictionary::fromString(text, "structureProperties");
  r.config = readStructureProperties(dict, r.diagnostics, r.settings);
  return r;
}

TEST(BeamConfig, ReadsAPlate) {
  const ReadResult r = read(validText);
  ASSERT_FALSE(r.diagnostics.hasErrors()) << r.diagnostics.format();
  ASSERT_EQ(r.config.plates.size(), 1u);
  const PlateConfig& p = r.config.plates.front();
  EXPECT_EQ(p.name, "kimmoun");
  EXPECT_EQ(p.patch, "plate");
  EXPECT_NEAR(p.base.x(), 14.5, 1e-15);
  EXPECT_NEAR(p.direction[1], 1.0, 1e-15);  // normalised (x z)
  EXPECT_EQ(p.stiffness, StiffnessModel::PlateStrip);
  EXPECT_EQ(p.faces, WetFaces::Both);
  EXPECT_EQ(p.load, LoadKind::DynamicPressure);
  EXPECT_NEAR(p.alpha, -0.1, 1e-15);
  EXPECT_NEAR(p.width, 1.0, 1e-15);  // default
  ASSERT_EQ(p.supports.size(), 2u);
  EXPECT_EQ(p.supports[1].type, SupportType::Pinned);
  EXPECT_NEAR(p.supports[1].position, 0.88, 1e-15);
  // EI = E t^3 / (12 (1 - nu^2)) and m = rho t, computed by hand: 3.25e9 * 6.4e-8 / 12 / 0.84.
  EXPECT_NEAR(p.bendingStiffness(), 3.25e9 * 6.4e-8 / 12.0 / 0.84, 1e-12 * p.bendingStiffness());
  EXPECT_NEAR(p.massPerLength(), 1190 * 0.004, 1e-12);
  // elements 0 (default): length / spacing.
  EXPECT_EQ(p.elementCount(0.0089), 112);
  EXPECT_THROW(p.elementCount(0.0), InputError);
  const BeamModel beam = makeBeamModel(p, 0.01);
  EXPECT_EQ(beam.elementCount(), 100);
  EXPECT_EQ(beam.freeDofCount(), 2 * 101 - 3);
}

TEST(BeamConfig, MisspeltKeyGetsASuggestion) {
  std::string text = validText;
  text.replace(text.find("thickness   0.004"), 17, "thicknes    0.004");
  const ReadResult r = read(text);
  const std::string errors = r.diagnostics.format();
  EXPECT_NE(
      errors.find("structureProperties:10: unknown key 'thicknes' in structureProperties::plate; did you "
                  "mean 'thickness'?"),
      std::string::npos)
      << errors;
  EXPECT_NE(errors.find("missing required key 'thickness' in structureProperties::plate"), std::string::npos)
      << errors;
}

TEST(BeamConfig, RangeAndChoiceErrors) {
  std::string text = validText;
  text.replace(text.find("alpha       -0.1"), 16, "alpha       -0.5");
  text.replace(text.find("faces       both"), 16, "faces       bth ");
  const ReadResult r = read(text);
  const std::string errors = r.diagnostics.format();
  EXPECT_NE(errors.find("key 'alpha': expected a scalar in [-0.3333333333333333, 0] [-], got '-0.5'"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("'bth' is not a valid choice; expected one of one, both; did you mean 'both'?"),
            std::string::npos)
      << errors;
}

TEST(BeamConfig, UnsupportedPlateIsReportedByName) {
  std::string text = validText;
  const auto from = text.find("( { type clamped");
  const auto to = text.find(");", from) + 2;
  text.replace(from, to - from, "( { type free; position 1; } );");
  const ReadResult r = read(text);
  EXPECT_NE(r.diagnostics.format().find("plate 'kimmoun': the supports do not prevent rigid-body motion"),
            std::string::npos)
      << r.diagnostics.format();
  // The model builder refuses the same plate (the solver would not get past the reader, tools might).
  PlateConfig p = r.config.plates.front();
  try {
    makeBeamModel(p, 0.05);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plate 'kimmoun'"), std::string::npos) << e.what();
  }
}

TEST(BeamConfig, SupportBeyondThePlateAndZeroDirection) {
  std::string text = validText;
  text.replace(text.find("position 0.88"), 13, "position 1.25");
  text.replace(text.find("(0 2)"), 5, "(0 0)");
  const std::string errors = read(text).diagnostics.format();
  EXPECT_NE(
      errors.find("plate 'kimmoun': a pinned support at position 1.250000 m lies beyond the plate length"),
      std::string::npos)
      << errors;
  EXPECT_NE(errors.find("plate 'kimmoun': the direction must be a non-zero vector"), std::string::npos)
      << errors;
}

TEST(BeamConfig, AbsentFileMeansNoPlates) {
  io::Diagnostics diagnostics;
  std::vector<io::EffectiveSetting> settings;
  std::vector<std::shared_ptr<io::Dictionary>> dictionaries;
  const auto config =
      readStructureProperties(std::filesystem::path("noSuchCase"), diagnostics, settings, dictionaries);
  EXPECT_TRUE(config.plates.empty());
  EXPECT_FALSE(diagnostics.hasErrors());
  EXPECT_TRUE(dictionaries.empty());
}

TEST(BeamConfig, EveryKeyIsDocumentedInTheReference) {
  read(validText);  // registers the schemas
  const auto& registry = io::SchemaRegistry::instance();
  for (const char* name :
       {"structureProperties", "structureProperties::plate", "structureProperties::support"}) {
    const io::DictSchema* schema = registry.find(name);
    ASSERT_NE(schema, nullptr) << name;
    for (const io::KeyDecl& key : schema->keys) {
      EXPECT_FALSE(key.doc.empty()) << name << "/" << key.name;
      if (key.type == io::KeyType::Scalar || key.type == io::KeyType::Vector) {
        EXPECT_FALSE(key.unit.empty()) << name << "/" << key.name;
      }
    }
  }
  const std::string markdown = io::dictionaryReferenceMarkdown({registry.find("structureProperties::plate")});
  EXPECT_NE(markdown.find("| `stiffness` | word | *required* | beam, plateStrip |"), std::string::npos)
      << markdown;
}

}  // namespace
}  // namespace mlpgr::beam
