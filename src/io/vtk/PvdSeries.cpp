// The ParaView .pvd collection file: a small XML list of (timestep, part, file) data sets.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "io/vtk/VtkPolyData.hpp"

namespace mlpgr::io::vtk {

namespace {

/// Two times are the same output time when they differ by at most this relative amount (the
/// file stores 15 significant digits, so a reloaded time differs from the original by <= 5e-15).
bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

std::string escapeXml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string unescapeXml(const std::string& text) {
  static const std::pair<const char*, char> entities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [entity, c] : entities) {
      const std::string_view name(entity);
      if (text.compare(i, name.size(), name) == 0) {
        out += c;
        i += name.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

/// 15 significant digits: short for the usual output times (0.05 * k prints as 0.15, not
/// 0.15000000000000002) yet well within the 1e-12 relative tolerance of sameTime() on reload.
std::string formatTime(double time) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.15g", time);
  return buffer;
}

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

/// The value of attribute `name` in the element text `element`; false if absent.
bool attribute(const std::string& element, const std::string& name, std::string& value) {
  std::size_t pos = 0;
  while ((pos = element.find(name, pos)) != std::string::npos) {
    const bool startsWord = pos > 0 && isSpace(element[pos - 1]);
    std::size_t cursor = pos + name.size();
    while (cursor < element.size() && isSpace(element[cursor])) ++cursor;
    if (startsWord && cursor < element.size() && element[cursor] == '=') {
      ++cursor;
      while (cursor < element.size() && isSpace(element[cursor])) ++cursor;
      if (cursor >= element.size() || (element[cursor] != '"' && element[cursor] != '\'')) return false;
      const char quote = element[cursor];
      const std::size_t end = element.find(quote, cursor + 1);
      if (end == std::string::npos) return false;
      value = unescapeXml(element.substr(cursor + 1, end - cursor - 1));
      return true;
    }
    pos += name.size();
  }
  return false;
}

PvdSeries::Item parseDataSet(const std::string& element, const std::filesystem::path& file) {
  std::string timeText;
  PvdSeries::Item item{0.0, ""};
  const bool complete = attribute(element, "timestep", timeText) && attribute(element, "file", item.file);
  if (!complete || item.file.empty()) {
    throw IoError("cannot read '" + file.string() + "': DataSet entry without timestep or file: " + element);
  }
  char* end = nullptr;
  item.time = std::strtod(timeText.c_str(), &end);
  if (end == timeText.c_str() || *end != '\0' || !std::isfinite(item.time)) {
    throw IoError("cannot read '" + file.string() + "': bad timestep '" + timeText + "'");
  }
  return item;
}

std::string readWholeFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read '" + file.string() + "'");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw IoError("cannot read '" + file.string() + "'");
  return content.str();
}

}  // namespace

PvdSeries::PvdSeries(std::filesystem::path file) : file_(std::move(file)) {}

void PvdSeries::load() {
  items_.clear();
  std::error_code ec;
  if (!std::filesystem::exists(file_, ec)) return;
  const std::string content = readWholeFile(file_);
  if (content.find("<VTKFile") == std::string::npos || content.find("Collection") == std::string::npos) {
    throw IoError("cannot read '" + file_.string() + "': not a ParaView collection (.pvd) file");
  }
  std::vector<Item> loaded;
  const std::string tag = "<DataSet";
  for (std::size_t pos = content.find(tag); pos != std::string::npos; pos = content.find(tag, pos)) {
    const std::size_t end = content.find('>', pos);
    if (end == std::string::npos) {
      throw IoError("cannot read '" + file_.string() + "': truncated DataSet entry");
    }
    loaded.push_back(parseDataSet(content.substr(pos, end - pos), file_));
    pos = end;
  }
  std::stable_sort(loaded.begin(), loaded.end(),
                   [](const Item& a, const Item& b) { return a.time < b.time; });
  items_ = std::move(loaded);
}

void PvdSeries::add(double time, const std::string& relativeFile) {
  for (const auto& item : items_) {
    if (sameTime(item.time, time) && item.file == relativeFile) return;  // already listed
  }
  // After every entry at the same time (within rounding): later parts keep their order.
  const auto after = std::find_if(items_.begin(), items_.end(), [time](const Item& item) {
    return item.time > time && !sameTime(item.time, time);
  });
  items_.insert(after, Item{time, relativeFile});
}

void PvdSeries::truncateAfter(double time) {
  const double limit = time + 1e-12 * std::max(1.0, std::abs(time));
  const std::filesystem::path folder = file_.parent_path();
  std::erase_if(items_, [&](const Item& item) {
    std::error_code ec;
    return item.time > limit || !std::filesystem::exists(folder / item.file, ec);
  });
}

void PvdSeries::removeTime(double time) {
  std::erase_if(items_, [time](const Item& item) { return sameTime(item.time, time); });
}

void PvdSeries::write() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (std::size_t i = 0; i < items_.size(); ++i) {
    int part = 0;
    for (std::size_t j = i; j > 0 && sameTime(items_[j - 1].time, items_[i].time); --j) ++part;
    out << "    <DataSet timestep=\"" << formatTime(items_[i].time) << "\" group=\"\" part=\"" << part
        << "\" file=\"" << escapeXml(items_[i].file) << "\"/>\n";
  }
  out << "  </Collection>\n"
      << "</VTKFile>\n";
  writeFileAtomic(file_, out.str());
}

}  // namespace mlpgr::io::vtk
