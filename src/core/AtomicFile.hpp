#pragma once
// Atomic file replacement: write to a temporary name in the same folder, flush, then rename.
#include <filesystem>
#include <functional>
#include <string>

namespace mlpgr {

/// Writes `content` to `target` atomically (a reader sees the old file or the new one, never half).
void writeFileAtomic(const std::filesystem::path& target, const std::string& content);

/// Calls `writer(temporaryPath)` then renames the temporary file onto `target`.
/// If the writer throws, the temporary is removed and `target` is untouched.
void replaceFileAtomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path&)>& writer);

/// Temporary sibling name used by the atomic writers (".name.tmp.<pid>").
std::filesystem::path temporarySibling(const std::filesystem::path& target);

}  // namespace mlpgr
