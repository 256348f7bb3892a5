#include "pcd_header.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <vector>

#include "autoscan/sim/errors.h"

namespace autoscan::sim::detail {
namespace {

struct Header {
  std::vector<std::string> fields;
  std::vector<int> sizes;
  std::vector<char> types;
  std::vector<int> counts;
  std::size_t points = 0;
  std::string data;  // ascii, binary or binary_compressed
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
};

Eigen::Isometry3d ParseViewpoint(std::istringstream& words, const std::string& path) {
  double v[7];
  for (double& x : v) words >> x;
  if (!words) throw InputError(path + ": VIEWPOINT needs tx ty tz qw qx qy qz");
  return Eigen::Translation3d(v[0], v[1], v[2]) *
         Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized();
}

// The numbers of a SIZE, COUNT, WIDTH, HEIGHT or POINTS line, each a whole number from `least`
// to 2^31 - 1: PCL reads them into ints, and a number beyond that sized the cloud by whatever it
// wrapped to (found by fuzzing: COUNT 199999999999 took 2 GB) or threw from its header reader
// (POINTS of 120 digits).
std::vector<int> WholeNumbers(std::istream& words, const std::string& key, const std::string& path,
                              int number, int least = 1) {
  std::vector<int> values;
  for (std::string word; words >> word;) {
    const bool digits = word.size() <= 10 && std::all_of(word.begin(), word.end(), [](char c) {
                          return c >= '0' && c <= '9';
                        });
    const long long value = digits ? std::stoll(word) : -1;
    if (!digits || value < least || value > std::numeric_limits<int>::max()) {
      throw InputError(path + ":" + std::to_string(number) + ": " + key + " '" +
                       word.substr(0, 40) + "' is not a whole number from " +
                       std::to_string(least) + " to 2147483647");
    }
    values.push_back(static_cast<int>(value));
  }
  return values;
}

// The one number of a WIDTH, HEIGHT or POINTS line.
std::size_t OneNumber(std::istream& words, const std::string& key, const std::string& path,
                      int number) {
  const std::vector<int> values = WholeNumbers(words, key, path, number, 0);
  if (values.size() != 1) {
    throw InputError(path + ":" + std::to_string(number) + ": " + key +
                     " needs one whole number (it has " + std::to_string(values.size()) + ")");
  }
  return static_cast<std::size_t>(values[0]);
}

// PCL's reader goes on reading header lines after DATA: empty lines, comments and VERSION lines
// are passed over, and a line that then begins with a header word is parsed as one (a FIELDS
// line without names there crashed it: found by fuzzing). Data that begins so is refused; the
// stream is left where the data begins.
void CheckDataIsNotReadAsHeader(std::istream& in, const std::string& path, int number) {
  const std::streampos data = in.tellg();
  static const char* const kWords[] = {"FIELDS", "COLUMNS", "SIZE",      "TYPE",   "COUNT",
                                       "WIDTH",  "HEIGHT",  "VIEWPOINT", "POINTS", "DATA"};
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    const std::size_t start = line.find_first_not_of(" \t\r\n\v\f");
    const std::string word = start == std::string::npos
                                 ? ""
                                 : line.substr(start, line.find_first_of(" \t\r", start) - start);
    if (word.rfind('#', 0) == 0 || word.rfind("VERSION", 0) == 0) continue;
    for (const char* w : kWords) {
      if (word.rfind(w, 0) == 0) {
        throw InputError(path + ":" + std::to_string(number) +
                         ": the data after DATA begins with '" + std::string(w) +
                         "', which PCL's reader takes for a header line; the file is damaged");
      }
    }
    break;
  }
  in.clear();
  in.seekg(data);
}

Header ReadHeader(std::istream& in, const std::string& path) {
  Header h;
  bool have_points = false;
  std::size_t width = 0, height = 1;
  int number = 0;
  for (std::string line; h.data.empty() && std::getline(in, line);) {
    ++number;
    // PCL splits header lines at spaces, tabs and carriage returns only: another control
    // character (a vertical tab, a form feed) would join two words and crash its reader.
    const auto odd = std::find_if(line.begin(), line.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return (u < 0x20 && c != '\t' && c != '\r') || u == 0x7f;
    });
    if (odd != line.end()) {
      throw InputError(path + ":" + std::to_string(number) +
                       ": a PCD header line holds a control character (byte " +
                       std::to_string(static_cast<unsigned char>(*odd)) +
                       "); separate its words with spaces");
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key.empty() && !line.empty()) {
      // An empty line is skipped by PCL's reader; one of blanks, even a lone carriage return,
      // crashed it (found by fuzzing).
      throw InputError(
          path + ":" + std::to_string(number) +
          ": a PCD header line holds only blanks (spaces, tabs, carriage returns); remove it");
    }
    if (key.empty() || key[0] == '#' || key == "VERSION") continue;
    if (key == "FIELDS") {
      for (std::string f; words >> f;) h.fields.push_back(f);
    } else if (key == "SIZE") {
      h.sizes = WholeNumbers(words, key, path, number);
    } else if (key == "TYPE") {
      for (char v; words >> v;) h.types.push_back(v);
    } else if (key == "COUNT") {
      h.counts = WholeNumbers(words, key, path, number);
    } else if (key == "WIDTH") {
      width = OneNumber(words, key, path, number);
    } else if (key == "HEIGHT") {
      height = OneNumber(words, key, path, number);
    } else if (key == "POINTS") {
      h.points = OneNumber(words, key, path, number);
      have_points = true;
    } else if (key == "VIEWPOINT") {
      h.viewpoint = ParseViewpoint(words, path);
    } else if (key == "DATA") {
      words >> h.data;
      if (h.data != "binary" && h.data != "ascii" && h.data != "binary_compressed") {
        throw InputError(path + ": PCD DATA '" + h.data +
                         "' is not an encoding PCD has; use ascii, binary or binary_compressed");
      }
    } else {
      // PCL's reader stops its header at such a line and then reads past its buffers.
      throw InputError(path + ":" + std::to_string(number) + ": '" + key.substr(0, 40) +
                       "' is not a PCD header line (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, "
                       "HEIGHT, VIEWPOINT, POINTS, DATA or a # comment); fix or remove it");
    }
  }
  if (h.data.empty()) throw InputError(path + ": not a PCD file (no DATA line)");
  CheckDataIsNotReadAsHeader(in, path, number);
  if (!have_points) h.points = width * height;
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  return h;
}

void CheckFields(const Header& h, const std::string& path) {
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size()) {
    throw InputError(path + ": FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  }
  bool x = false, y = false, z = false;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    const int s = h.sizes[i];
    const char t = h.types[i];
    const bool ok = h.counts[i] >= 1 &&
                    (t == 'F' ? (s == 4 || s == 8)
                              : (t == 'U' || t == 'I') && (s == 1 || s == 2 || s == 4 || s == 8));
    if (!ok) {
      throw InputError(path + ": field " + h.fields[i] + " (TYPE " + t + ", SIZE " +
                       std::to_string(s) + ", COUNT " + std::to_string(h.counts[i]) +
                       ") is not a PCD type; use F of size 4 or 8, U or I of 1, 2, 4 or 8, COUNT "
                       "1 or more");
    }
    x = x || h.fields[i] == "x";
    y = y || h.fields[i] == "y";
    z = z || h.fields[i] == "z";
  }
  if (!x || !y || !z) throw InputError(path + ": a PCD file needs fields x, y and z (FIELDS)");
}

// A header's POINTS is checked against the bytes after the header before anything is sized by
// it: binary data holds each point's record (`record_bytes`), ascii data at least a character
// and a separator a point (the last point's may end the file). PCL checks compressed data.
void CheckPointsFit(std::istream& in, const Header& h, std::size_t record_bytes,
                    const std::string& path) {
  if (h.data == "binary_compressed") return;
  const bool binary = h.data == "binary";
  const std::istream::pos_type data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto left = static_cast<std::uintmax_t>(in.tellg() - data_start);
  in.seekg(data_start);
  const std::uintmax_t per_point = binary ? record_bytes : 2u;
  const std::uintmax_t last_separator = binary ? 0 : 1;
  if (per_point > 0 && h.points > (left + last_separator) / per_point) {
    throw InputError(path + ": PCD data is shorter than its POINTS " + std::to_string(h.points) +
                     " say (" + std::to_string(left) + " bytes after the header, at least " +
                     std::to_string(per_point) + " a point); fix POINTS (and WIDTH x HEIGHT)");
  }
}

// Every ascii point has one number (or nan) per value the fields declare.
void CheckAsciiValues(std::istream& in, const Header& h, const std::string& path) {
  std::vector<std::string> names;  // the field each value of a point belongs to
  for (std::size_t f = 0; f < h.fields.size(); ++f)
    names.insert(names.end(), h.counts[f], h.fields[f]);
  std::size_t point = 0;
  for (std::string line; point < h.points && std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream words(line);
    std::size_t k = 0;
    for (std::string word; words >> word; ++k) {
      char* end = nullptr;
      std::strtod(word.c_str(), &end);
      if (k >= names.size() || end == word.c_str() || *end != '\0') {
        throw InputError(path + ": ascii PCD point " + std::to_string(point) +
                         (k >= names.size()
                              ? " has more values than its fields"
                              : " field " + names[k] + ": '" + word + "' is not a number") +
                         "; fix the data or the header");
      }
    }
    if (k < names.size()) {
      throw InputError(path + ": ascii PCD point " + std::to_string(point) + " field " + names[k] +
                       " is missing; fix the data or the header");
    }
    ++point;
  }
  if (point < h.points) {
    throw InputError(path + ": ascii PCD data ends after " + std::to_string(point) + " of its " +
                     std::to_string(h.points) + " POINTS; fix POINTS (and WIDTH x HEIGHT)");
  }
}

}  // namespace

Eigen::Isometry3d CheckPcdFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": point cloud file not found");
  const Header h = ReadHeader(in, path);
  CheckFields(h, path);
  std::size_t record_bytes = 0;
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    record_bytes += static_cast<std::size_t>(h.sizes[f]) * static_cast<std::size_t>(h.counts[f]);
  }
  CheckPointsFit(in, h, record_bytes, path);
  if (h.data == "ascii") CheckAsciiValues(in, h, path);
  return h.viewpoint;
}

}  // namespace autoscan::sim::detail
