#include "ply_header.h"

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "autoscan/sim/errors.h"

namespace autoscan::sim::detail {
namespace {

// Bytes of a PLY scalar type (both the old and the sized names), 0 for an unknown one.
std::size_t TypeBytes(const std::string& type) {
  static const std::map<std::string, std::size_t> bytes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = bytes.find(type);
  return it == bytes.end() ? 0 : it->second;
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t properties = 0;
  std::size_t least_bytes = 0;  // a record's smallest binary size (a list: its count alone)
  int line = 0;
};

}  // namespace

void CheckPlyFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": point cloud file not found");
  std::string line, format;
  std::vector<Element> elements;
  int number = 0;
  bool ended = false;
  while (!ended && std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const std::string where = path + ":" + std::to_string(number);
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      e.line = number;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos) {
        throw InputError(where + ": PLY element '" + e.name + "' has count '" + count +
                         "'; give the number of records (a whole number)");
      }
      e.count = count.size() > 19 ? UINT64_MAX : std::stoull(count);  // beyond any file
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) throw InputError(where + ": a PLY property before any element");
      std::string type;
      words >> type;
      Element& e = elements.back();
      ++e.properties;
      if (type == "list") {
        std::string count_type;
        words >> count_type;
        e.least_bytes += TypeBytes(count_type);
      } else {
        e.least_bytes += TypeBytes(type);
      }
    } else if (keyword == "end_header") {
      ended = true;
    } else if (keyword != "ply" && keyword != "comment" && keyword != "obj_info") {
      throw InputError(where + ": '" + keyword.substr(0, 40) +
                       "' is not a PLY header line (ply, format, comment, obj_info, element, "
                       "property, end_header); fix or remove it");
    }
  }
  if (!ended) throw InputError(path + ": PLY header has no end_header line; re-save the file");
  const std::streampos data = in.tellg();
  in.seekg(0, std::ios::end);
  const auto left = static_cast<std::uint64_t>(in.tellg() - data);
  for (const Element& e : elements) {
    if (e.properties == 0 && e.count > 0) {
      // PCL's parser loops over such records, reading nothing: a count of 2^64 never ends.
      throw InputError(path + ":" + std::to_string(e.line) + ": PLY element '" + e.name + "' has " +
                       std::to_string(e.count) +
                       " records but no properties; give its properties or a count of 0");
    }
    // ascii: each value takes a character and a separator at least.
    const std::uint64_t least = format == "ascii" ? 2 * e.properties : e.least_bytes;
    if (least > 0 && e.count > left / least) {
      throw InputError(path + ":" + std::to_string(e.line) + ": PLY element '" + e.name +
                       "' says " + std::to_string(e.count) + " records, more than the " +
                       std::to_string(left) + " bytes after the header can hold; fix its count");
    }
  }
}

}  // namespace autoscan::sim::detail
