#include "solvers/FunctionObject.hpp"

#include <algorithm>

#include "solvers/Forces.hpp"
#include "solvers/Probes.hpp"
#include "solvers/RunStatistics.hpp"
#include "solvers/WaveGauges.hpp"

namespace mlpgr::solvers {

io::KeyDecl functionObjectTypeKey() {
  return io::wordKey("type", std::nullopt, {}, "Type of the function object.");
}

FunctionObjectRegistry& FunctionObjectRegistry::instance() {
  static FunctionObjectRegistry registry = [] {
    FunctionObjectRegistry r;
    r.add(runStatisticsType());
    r.add(waveGaugesType());
    r.add(probesType());
    r.add(forcesType());
    return r;
  }();
  return registry;
}

void FunctionObjectRegistry::add(FunctionObjectType type) {
  auto same = [&](const FunctionObjectType& t) { return t.type == type.type; };
  if (auto it = std::find_if(types_.begin(), types_.end(), same); it != types_.end())
    *it = std::move(type);
  else
    types_.push_back(std::move(type));
}

const FunctionObjectType* FunctionObjectRegistry::find(std::string_view type) const {
  for (const auto& t : types_)
    if (t.type == type) return &t;
  return nullptr;
}

std::vector<std::string> FunctionObjectRegistry::types() const {
  std::vector<std::string> names;
  for (const auto& t : types_) names.push_back(t.type);
  std::sort(names.begin(), names.end());
  return names;
}

namespace {
std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out.empty() ? "(none)" : out;
}

/// The type word of one function object entry, or "" after reporting why there is none.
std::string typeOf(const io::Entry& entry, io::Diagnostics& diagnostics) {
  const io::Dictionary& dict = entry.tokens.front().asDict();
  const io::Entry* type = dict.findEntry("type");
  if (!type) {
    diagnostics.error(entry.position, "function object '" + entry.key +
                                          "' has no 'type' entry; valid types: " +
                                          joined(FunctionObjectRegistry::instance().types()));
    return "";
  }
  if (type->tokens.size() != 1 || !type->tokens.front().isWord()) {
    diagnostics.error(type->position, "function object '" + entry.key + "': 'type' must be one word, got " +
                                          type->valueString());
    return "";
  }
  return type->tokens.front().text();
}

void reportUnknownType(const io::Entry& typeEntry, const std::string& type, io::Diagnostics& diagnostics) {
  const auto valid = FunctionObjectRegistry::instance().types();
  std::string message = "unknown function object type '" + type + "'; valid types: " + joined(valid);
  if (const std::string near = io::nearestKey(type, valid); !near.empty())
    message += "; did you mean '" + near + "'?";
  diagnostics.error(typeEntry.position, message);
}
}  // namespace

std::vector<std::unique_ptr<FunctionObject>> createFunctionObjects(
    const io::Dictionary* functions, const FunctionObjectContext& context, io::Diagnostics& diagnostics,
    std::vector<io::EffectiveSetting>* settings) {
  std::vector<std::unique_ptr<FunctionObject>> objects;
  if (!functions) return objects;
  for (const io::Entry& entry : functions->entries()) {
    entry.used = true;
    if (!entry.isDict()) {
      diagnostics.error(entry.position,
                        "functions: '" + entry.key + "' must be a sub-dictionary { type ...; }");
      continue;
    }
    const std::string type = typeOf(entry, diagnostics);
    if (type.empty()) {
      entry.tokens.front().asDict().markAllUsed();  // reported once, not again as unused entries
      continue;
    }
    const FunctionObjectType* declared = FunctionObjectRegistry::instance().find(type);
    if (!declared) {
      reportUnknownType(*entry.tokens.front().asDict().findEntry("type"), type, diagnostics);
      entry.tokens.front().asDict().markAllUsed();
      continue;
    }
    io::DictReader reader(entry.tokens.front().asDict(), *declared->schema, diagnostics);
    (void)reader.word("type");
    auto object = declared->create(entry.key, reader, context);
    reader.finish();
    if (settings)
      for (auto setting : reader.settings()) {
        setting.key = "functions/" + entry.key + "/" + setting.key;
        settings->push_back(std::move(setting));
      }
    if (object) objects.push_back(std::move(object));
  }
  return objects;
}

}  // namespace mlpgr::solvers
