#include "variable_list.hpp"

#include "fmu_description.hpp"
#include "ssp_system.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace aerowrench::cosim {
namespace {

constexpr size_t kColumns = 6;
using Row = std::array<std::string, kColumns>;

std::string or_dash(const std::string& text) { return text.empty() ? "-" : text; }

// An Enumeration's start with its item's name: "3 (bounded_min_norm)".
std::string start_text(const ScalarVariable& v) {
  const std::string start = v.start.value_or("");
  for (const auto& [name, value] : v.items) {
    if (std::to_string(value) == start) return start + " (" + name + ")";
  }
  return or_dash(start);
}

// The description, with an Enumeration's items (the names --set takes).
std::string description_text(const ScalarVariable& v) {
  if (v.items.empty()) return v.description;
  return v.description + " [items: " + item_list(v.items) + "]";
}

}  // namespace

std::string variable_listing(const std::filesystem::path& system_file) {
  const LoadedSystem loaded = load_system(system_file);
  std::map<std::filesystem::path, ModelDescription> models;  // an FMU used twice is read once
  std::vector<Row> rows{{"variable", "causality", "type", "unit", "start", "description"}};
  for (const SspComponent& c : loaded.system.components) {
    auto model = models.find(c.source);
    if (model == models.end()) {
      const TempDir unzipped("aerowrench-list-");
      model = models.emplace(c.source, unzip_model_description(c.source, unzipped.path())).first;
    }
    for (const ScalarVariable& v : model->second.variables) {
      rows.push_back({c.name + "." + v.name, causality_name(v.causality), type_name(v.type),
                      or_dash(v.unit), start_text(v), description_text(v)});
    }
  }
  std::array<size_t, kColumns> width{};
  for (const Row& row : rows) {
    for (size_t i = 0; i < kColumns; ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string text;
  for (const Row& row : rows) {
    std::string line;
    for (size_t i = 0; i + 1 < kColumns; ++i) {
      line += row[i];
      line.append(width[i] + 2 - row[i].size(), ' ');
    }
    line += row.back();
    line.erase(line.find_last_not_of(' ') + 1);
    text += line + '\n';
  }
  return text;
}

}  // namespace aerowrench::cosim
