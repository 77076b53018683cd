#include "injury/result_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace legsim::injury {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int line_of(const std::string& text, size_t pos) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// Splits one CSV line; fields may be double-quoted (a quote inside doubled, RFC 4180).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// "NAME [UNIT]" -> name, unit.
void split_header(const std::string& h, std::string& name, std::string& unit) {
  const size_t open = h.rfind('[');
  const size_t close = h.rfind(']');
  if (open != std::string::npos && close != std::string::npos && close > open) {
    unit = h.substr(open + 1, close - open - 1);
    name = h.substr(0, open);
  } else {
    name = h;
    unit.clear();
  }
  while (!name.empty() && name.back() == ' ') name.pop_back();
  while (!name.empty() && name.front() == ' ') name.erase(name.begin());
}

std::string attribute(const std::string& tag, const std::string& key) {
  const std::string pat = " " + key + "=\"";
  const size_t p = tag.find(pat);
  if (p == std::string::npos) return {};
  const size_t start = p + pat.size();
  const size_t end = tag.find('"', start);
  return end == std::string::npos ? std::string{} : tag.substr(start, end - start);
}

template <typename T>
void widen(const std::string& raw, std::vector<double>& out) {
  const size_t n = raw.size() / sizeof(T);
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, raw.data() + i * sizeof(T), sizeof(T));
    out[i] = static_cast<double>(v);
  }
}

size_t type_size(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int8" || type == "UInt8") return 1;
  return 0;
}

void decode_values(const std::string& type, const std::string& raw, std::vector<double>& out) {
  if (type == "Float64")
    widen<double>(raw, out);
  else if (type == "Float32")
    widen<float>(raw, out);
  else if (type == "Int64")
    widen<int64_t>(raw, out);
  else if (type == "UInt64")
    widen<uint64_t>(raw, out);
  else if (type == "Int32")
    widen<int32_t>(raw, out);
  else if (type == "UInt32")
    widen<uint32_t>(raw, out);
  else if (type == "Int16")
    widen<int16_t>(raw, out);
  else if (type == "UInt16")
    widen<uint16_t>(raw, out);
  else if (type == "Int8")
    widen<int8_t>(raw, out);
  else
    widen<uint8_t>(raw, out);
}

}  // namespace

const Channel* ChannelTable::find(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

ChannelTable read_channel_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open file");
  ChannelTable t;
  std::string line;
  int lineno = 0;
  size_t columns = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const auto fields = split_csv(line);
    if (columns == 0) {
      columns = fields.size();
      if (columns < 1)
        throw InputError(SourceLocation{path, lineno, 0}, "expected a header row \"time [s]\",...");
      std::string name, unit;
      split_header(fields[0], name, unit);
      if (name != "time")
        throw InputError(
            SourceLocation{path, lineno, 1},
            "expected the first column to be \"time [s]\", found \"" + fields[0] + "\"");
      for (size_t i = 1; i < columns; ++i) {
        Channel c;
        split_header(fields[i], c.name, c.unit);
        t.channels.push_back(c);
      }
      continue;
    }
    if (fields.size() != columns)
      throw InputError(SourceLocation{path, lineno, 0}, "expected " + std::to_string(columns) +
                                                            " values, found " +
                                                            std::to_string(fields.size()));
    for (size_t i = 0; i < columns; ++i) {
      // strtod, not stod: a channel that decays to zero passes through subnormal values (the
      // filter writes them, e.g. -2.1e-308), which strtod returns with ERANGE and stod rejects.
      // Overflow stays an error.
      const char* begin = fields[i].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &end);
      bool ok = end != begin && !(errno == ERANGE && std::abs(v) == HUGE_VAL);
      while (ok && *end == ' ') ++end;
      if (!ok || *end != '\0')
        throw InputError(SourceLocation{path, lineno, static_cast<int>(i) + 1},
                         "expected a number in column " + std::to_string(i + 1) + ", found \"" +
                             fields[i] + "\"");
      if (i == 0) {
        if (!t.time.empty() && !(v > t.time.back()))
          throw InputError(SourceLocation{path, lineno, 1}, "expected time to increase");
        t.time.push_back(v);
      } else {
        t.channels[i - 1].values.push_back(v);
      }
    }
  }
  if (columns == 0)
    throw InputError(SourceLocation{path, 0, 0}, "expected a header row, file is empty");
  return t;
}

std::vector<PvdEntry> read_pvd(const std::string& path) {
  const std::string text = slurp(path);
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<PvdEntry> out;
  size_t pos = 0;
  while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
    const size_t end = text.find('>', pos);
    if (end == std::string::npos)
      throw InputError(SourceLocation{path, line_of(text, pos), 0}, "unterminated <DataSet> tag");
    // Built by append: "x" + std::string&& trips GCC 12's false -Wrestrict (PR 105329).
    std::string tag(1, ' ');
    tag.append(text, pos + 8, end - pos - 8);
    const std::string ts = attribute(tag, "timestep"), file = attribute(tag, "file");
    if (ts.empty() || file.empty())
      throw InputError(SourceLocation{path, line_of(text, pos), 0},
                       "expected <DataSet timestep=\"...\" file=\"...\"/>");
    PvdEntry e;
    try {
      e.time = std::stod(ts);
    } catch (const std::exception&) {
      throw InputError(SourceLocation{path, line_of(text, pos), 0},
                       "expected a number for timestep, found \"" + ts + "\"");
    }
    const std::filesystem::path f(file);
    e.file = f.is_absolute() ? file : (base / f).string();
    out.push_back(e);
    pos = end;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PvdEntry& a, const PvdEntry& b) { return a.time < b.time; });
  return out;
}

std::vector<int64_t> VtuState::cell_nodes(size_t c) const {
  const int64_t begin = c == 0 ? 0 : offsets[c - 1];
  return {connectivity.begin() + begin, connectivity.begin() + offsets[c]};
}

const DataArray* VtuState::cell(const std::string& name) const {
  const auto it = cell_data.find(name);
  return it == cell_data.end() ? nullptr : &it->second;
}

const DataArray* VtuState::point(const std::string& name) const {
  const auto it = point_data.find(name);
  return it == point_data.end() ? nullptr : &it->second;
}

VtuState read_vtu(const std::string& path) {
  const std::string text = slurp(path);
  if (text.find("<VTKFile") == std::string::npos ||
      text.find("UnstructuredGrid") == std::string::npos)
    throw InputError(SourceLocation{path, 1, 0}, "expected a VTK XML UnstructuredGrid file");
  if (text.find("compressor=") != std::string::npos)
    throw InputError(SourceLocation{path, 1, 0},
                     "compressed .vtu arrays are not supported (expected uncompressed binary)");
  const bool header32 = text.find("header_type=\"UInt32\"") != std::string::npos;
  VtuState s;
  enum class Section { none, points, cells, point_data, cell_data } section = Section::none;
  size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos) {
    const size_t end = text.find('>', pos);
    if (end == std::string::npos) break;
    const std::string tag = text.substr(pos + 1, end - pos - 1);
    const auto starts = [&](const char* w) { return tag.rfind(w, 0) == 0; };
    if (starts("Points"))
      section = Section::points;
    else if (starts("Cells"))
      section = Section::cells;
    else if (starts("PointData"))
      section = Section::point_data;
    else if (starts("CellData"))
      section = Section::cell_data;
    else if (starts("/Points") || starts("/Cells") || starts("/PointData") || starts("/CellData"))
      section = Section::none;
    if (!starts("DataArray")) {
      pos = end;
      continue;
    }
    const int line = line_of(text, pos);
    std::string t(1, ' ');
    t += tag;
    const std::string type = attribute(t, "type"), name = attribute(t, "Name"),
                      format = attribute(t, "format"), ncomp = attribute(t, "NumberOfComponents");
    if (format != "binary")
      throw InputError(
          SourceLocation{path, line, 0},
          "expected format=\"binary\" for DataArray \"" + name + "\", found \"" + format + "\"");
    if (type_size(type) == 0)
      throw InputError(SourceLocation{path, line, 0},
                       "unknown DataArray type \"" + type + "\" for \"" + name + "\"");
    const size_t close = text.find("</DataArray>", end);
    if (close == std::string::npos)
      throw InputError(SourceLocation{path, line, 0}, "unterminated DataArray \"" + name + "\"");
    std::string b64 = text.substr(end + 1, close - end - 1);
    b64.erase(std::remove_if(b64.begin(), b64.end(),
                             [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
              b64.end());
    bool ok = false;
    const std::string raw = base64_decode(b64, ok);
    const size_t hsize = header32 ? 4 : 8;
    if (!ok || raw.size() < hsize)
      throw InputError(SourceLocation{path, line, 0},
                       "invalid base64 in DataArray \"" + name + "\"");
    uint64_t bytes = 0;
    if (header32) {
      uint32_t b32 = 0;
      std::memcpy(&b32, raw.data(), 4);
      bytes = b32;
    } else {
      std::memcpy(&bytes, raw.data(), 8);
    }
    if (bytes != raw.size() - hsize || bytes % type_size(type) != 0)
      throw InputError(SourceLocation{path, line, 0},
                       "DataArray \"" + name + "\" header says " + std::to_string(bytes) +
                           " bytes, data holds " + std::to_string(raw.size() - hsize));
    DataArray a;
    a.components = ncomp.empty() ? 1 : std::max(1, std::atoi(ncomp.c_str()));
    decode_values(type, raw.substr(hsize), a.values);
    if (a.values.size() % static_cast<size_t>(a.components) != 0)
      throw InputError(SourceLocation{path, line, 0},
                       "DataArray \"" + name + "\" length is not a multiple of its components");
    switch (section) {
      case Section::points:
        if (a.components != 3)
          throw InputError(SourceLocation{path, line, 0}, "expected 3 components for Points");
        s.points.resize(a.tuples());
        for (size_t i = 0; i < a.tuples(); ++i) s.points[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2)};
        break;
      case Section::cells:
        if (name == "connectivity")
          s.connectivity.assign(a.values.begin(), a.values.end());
        else if (name == "offsets")
          s.offsets.assign(a.values.begin(), a.values.end());
        else if (name == "types")
          for (double v : a.values) s.types.push_back(static_cast<uint8_t>(v));
        break;
      case Section::point_data:
        s.point_data[name] = std::move(a);
        break;
      case Section::cell_data:
        s.cell_data[name] = std::move(a);
        break;
      case Section::none:
        break;
    }
    pos = close;
  }
  if (s.offsets.size() != s.types.size())
    throw InputError(SourceLocation{path, 0, 0}, "expected as many cell types as offsets");
  for (size_t c = 0; c < s.offsets.size(); ++c) {
    const int64_t prev = c == 0 ? 0 : s.offsets[c - 1];
    if (s.offsets[c] < prev || s.offsets[c] > static_cast<int64_t>(s.connectivity.size()))
      throw InputError(SourceLocation{path, 0, 0},
                       "cell offsets are not increasing within connectivity");
  }
  for (int64_t n : s.connectivity)
    if (n < 0 || n >= static_cast<int64_t>(s.points.size()))
      throw InputError(SourceLocation{path, 0, 0},
                       "connectivity refers to a point that does not exist");
  for (const auto& [name, a] : s.cell_data)
    if (a.tuples() != s.cells())
      throw InputError(SourceLocation{path, 0, 0}, "cell array \"" + name + "\" has " +
                                                       std::to_string(a.tuples()) + " tuples for " +
                                                       std::to_string(s.cells()) + " cells");
  for (const auto& [name, a] : s.point_data)
    if (a.tuples() != s.points.size())
      throw InputError(SourceLocation{path, 0, 0}, "point array \"" + name + "\" has " +
                                                       std::to_string(a.tuples()) + " tuples for " +
                                                       std::to_string(s.points.size()) + " points");
  return s;
}

namespace {
constexpr char b64chars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}

std::string base64_encode(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (static_cast<uint8_t>(bytes[i]) << 16) |
                       (static_cast<uint8_t>(bytes[i + 1]) << 8) |
                       static_cast<uint8_t>(bytes[i + 2]);
    out += b64chars[(v >> 18) & 63];
    out += b64chars[(v >> 12) & 63];
    out += b64chars[(v >> 6) & 63];
    out += b64chars[v & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = static_cast<uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<uint8_t>(bytes[i + 1]) << 8;
    out += b64chars[(v >> 18) & 63];
    out += b64chars[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? b64chars[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64_decode(const std::string& text, bool& ok) {
  ok = false;
  int map[256];
  std::fill(std::begin(map), std::end(map), -1);
  for (int i = 0; i < 64; ++i) map[static_cast<uint8_t>(b64chars[i])] = i;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  uint32_t acc = 0;
  int bits = 0;
  size_t pad = 0;
  for (char c : text) {
    if (c == '=') {
      ++pad;
      continue;
    }
    if (pad > 0) return {};  // data after padding
    const int v = map[static_cast<uint8_t>(c)];
    if (v < 0) return {};
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  ok = pad <= 2;
  return out;
}

}  // namespace legsim::injury
