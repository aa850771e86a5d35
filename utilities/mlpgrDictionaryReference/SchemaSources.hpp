#pragma once
// Every dictionary schema of the program, gathered for the dictionary reference: the schemas of
// system/, constant/ and the time directories, the function object types, and their nested schemas.
#include <string>
#include <vector>

#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::dictref {

/// One function object type as written in `functions { NAME { type TYPE; ... } }`.
struct FunctionObjectSchema {
  std::string type;
  const io::DictSchema* schema = nullptr;
};

/// Schemas without duplicates (by address), in the order they were added.
struct SchemaSet {
  std::vector<const io::DictSchema*> dictionaries;    ///< case files and nested schemas
  std::vector<FunctionObjectSchema> functionObjects;  ///< by type name

  /// Adds `schema` unless it is already in the set (as a dictionary or a function object).
  void add(const io::DictSchema* schema);
  void addFunctionObject(const std::string& type, const io::DictSchema* schema);
  bool contains(const io::DictSchema* schema) const;
};

/// Every schema of the linked libraries: the explicit accessor list of SchemaSources.cpp, then
/// whatever else is in io::SchemaRegistry, then every type of solvers::FunctionObjectRegistry.
SchemaSet collectSchemas();

}  // namespace mlpgr::dictref
