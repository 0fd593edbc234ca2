#include "io/mesh_file_checks.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vcrf/error.h"

namespace vcrf {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool parse_number(const std::string& token, double& out) {
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return ec == std::errc() && ptr == token.data() + token.size();
}

bool parse_count(const std::string& token, long long& out) {
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return ec == std::errc() && ptr == token.data() + token.size();
}

/// A byte of a text line that assimp's text readers and ours would split differently: a control
/// character other than tab and carriage return (NUL ends assimp's line, a vertical tab or form feed
/// separates numbers for us and not for it). Returns its position, or npos.
std::size_t control_character(const std::string& line) {
  for (std::size_t k = 0; k < line.size(); ++k) {
    const auto c = static_cast<unsigned char>(line[k]);
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) return k;
  }
  return std::string::npos;
}

std::string control_character_message(const std::string& line, std::size_t at, const std::string& where) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(line[at])));
  return where + " holds the control character " + hex + ": not a text file";
}

std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

// ---- PLY ------------------------------------------------------------------------------------------

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

struct PlyProperty {
  bool list = false;
  int count_size = 0;       ///< bytes of a list's count (binary)
  bool count_signed = false;
  int size = 0;             ///< bytes of a value (binary)
  bool is_signed = false;
  bool is_float = false;
  bool vertex_indices = false;  ///< the face list whose entries must name vertices
};

struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
};

/// Size in bytes, signedness and floatness of a PLY scalar type; false for an unknown type.
bool ply_type(const std::string& type, int& size, bool& is_signed, bool& is_float) {
  static const std::array<std::pair<const char*, int>, 16> kTypes{{{"char", 1}, {"int8", 1}, {"uchar", -1}, {"uint8", -1},
      {"short", 2}, {"int16", 2}, {"ushort", -2}, {"uint16", -2}, {"int", 4}, {"int32", 4}, {"uint", -4},
      {"uint32", -4}, {"float", 40}, {"float32", 40}, {"double", 80}, {"float64", 80}}};
  for (const auto& [name, code] : kTypes)
    if (type == name) {
      is_float = code >= 40;
      size = is_float ? code / 10 : (code < 0 ? -code : code);
      is_signed = code > 0 && !is_float;
      return true;
    }
  return false;
}

class PlyChecker {
 public:
  PlyChecker(const std::filesystem::path& file) : name_(file.string()), in_(file, std::ios::binary) {}

  void run() {
    if (!in_) return;  // the importer reports an unreadable file
    read_header();
    const std::uintmax_t file_size = std::filesystem::file_size(name_);
    const std::uintmax_t body = file_size - std::min<std::uintmax_t>(file_size, header_bytes_);
    // Every element takes at least this many bytes: the header's counts must fit in the file.
    long double least = 0;
    for (const PlyElement& e : elements_) {
      int per = 0;
      for (const PlyProperty& p : e.properties) per += format_ == PlyFormat::Ascii ? 2 : (p.list ? p.count_size : p.size);
      least += static_cast<long double>(e.count) * per;
    }
    if (least > static_cast<long double>(body))
      fail("the header declares more elements than the file holds (" + std::to_string(body) +
           " bytes of data, at least " + std::to_string(static_cast<unsigned long long>(std::min<long double>(least, 1e19L))) +
           " needed)");
    for (const PlyElement& e : elements_)
      for (unsigned long long k = 0; k < e.count; ++k) {
        if (format_ == PlyFormat::Ascii) next_line(e, k);
        for (const PlyProperty& p : e.properties) read_property(e, k, p);
        if (format_ == PlyFormat::Ascii && next_token_ < line_tokens_.size())
          fail(e.name + " " + std::to_string(k) +
               ": its line holds more values than its properties declare (an element missing, or the file truncated?)");
      }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(name_ + ": " + what); }

  void read_header() {
    std::string line;
    if (!std::getline(in_, line) || lower(line.substr(0, 3)) != "ply") fail("not a PLY file (no 'ply' line)");
    bool have_format = false;
    while (std::getline(in_, line)) {
      if (const auto at = control_character(line); at != std::string::npos)
        fail(control_character_message(line, at, "the PLY header"));
      const auto t = tokens_of(line);
      if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
      if (t[0] == "end_header") {
        if (!have_format) fail("PLY header without a format line");
        header_bytes_ = static_cast<std::uintmax_t>(in_.tellg());
        return;
      }
      // The grammar is held exactly (token counts, one element per name): where this check and
      // assimp could read a header differently, assimp's triangulation aborts or its post-processing
      // corrupts memory on what it read (fuzzing found both, tests/fuzz/regressions/mesh_ply).
      if (t[0] == "format" && t.size() != 3) fail("PLY format line '" + line + "' is not 'format TYPE 1.0'");
      if (t[0] == "element" && t.size() != 3) fail("PLY element line '" + line + "' is not 'element NAME COUNT'");
      if (t[0] == "element")
        for (const PlyElement& e : elements_)
          if (e.name == t[1]) fail("PLY header declares element '" + t[1] + "' twice");
      if (t[0] == "property" && t.size() != 3 && !(t.size() == 5 && t[1] == "list"))
        fail("PLY property line '" + line + "' is not 'property TYPE NAME' or 'property list COUNT TYPE NAME'");
      if (t[0] == "format" && t.size() >= 2) {
        if (have_format) fail("PLY header has two format lines");
        have_format = true;
        if (t[1] == "ascii") format_ = PlyFormat::Ascii;
        else if (t[1] == "binary_little_endian") format_ = PlyFormat::BinaryLittle;
        else if (t[1] == "binary_big_endian") format_ = PlyFormat::BinaryBig;
        else fail("unknown PLY format '" + t[1] + "'");
      } else if (t[0] == "element" && t.size() >= 3) {
        long long n = 0;
        if (!parse_count(t[2], n) || n < 0) fail("PLY element '" + t[1] + "' has count '" + t[2] + "'");
        elements_.push_back({t[1], static_cast<unsigned long long>(n), {}});
      } else if (t[0] == "property" && !elements_.empty()) {
        PlyProperty p;
        PlyElement& e = elements_.back();
        bool ok = false;
        if (t.size() >= 5 && t[1] == "list") {
          p.list = true;
          bool count_float = false;
          ok = ply_type(t[2], p.count_size, p.count_signed, count_float) && !count_float &&
               ply_type(t[3], p.size, p.is_signed, p.is_float);
          p.vertex_indices = e.name == "face" && (t[4] == "vertex_indices" || t[4] == "vertex_index");
        } else if (t.size() >= 3) {
          ok = ply_type(t[1], p.size, p.is_signed, p.is_float);
        }
        if (!ok) fail("PLY property line '" + line + "' is not understood");
        e.properties.push_back(p);
      } else if (!elements_.empty()) {
        // Inside an element a line this check does not understand may be one assimp reads otherwise
        // (a mangled property: the element's layout then differs, and assimp's triangulation aborts
        // on what it reads; fuzzing found it, tests/fuzz/regressions/mesh_ply).
        fail("PLY header line '" + line + "' in element '" + elements_.back().name + "' is not understood");
      }  // before the elements, other lines (comment text without "comment", as some exporters write:
         // Blender's "Created by ...") are left to assimp
    }
    fail("PLY header without 'end_header'");
  }

  unsigned long long vertex_count() const {
    for (const PlyElement& e : elements_)
      if (e.name == "vertex") return e.count;
    return 0;
  }

  [[noreturn]] void truncated(const PlyElement& e, unsigned long long k) const {
    fail("truncated: the data ends in " + e.name + " " + std::to_string(k) + " of the " +
         std::to_string(e.count) + " the header declares");
  }

  /// ASCII: element `k` of `e` is the next line that is not blank (assimp reads one element a line).
  void next_line(const PlyElement& e, unsigned long long k) {
    std::string line;
    do {
      if (!std::getline(in_, line)) truncated(e, k);
      if (const auto at = control_character(line); at != std::string::npos)
        fail(control_character_message(line, at, e.name + " " + std::to_string(k)));
      line_tokens_ = tokens_of(line);
    } while (line_tokens_.empty());
    next_token_ = 0;
  }

  /// The next value as a number (ASCII token of the element's line or binary scalar of `size` bytes).
  double next_value(const PlyElement& e, unsigned long long k, int size, bool is_signed, bool is_float) {
    if (format_ == PlyFormat::Ascii) {
      if (next_token_ >= line_tokens_.size())
        fail(e.name + " " + std::to_string(k) + ": its line ends before its last property (truncated?)");
      const std::string& token = line_tokens_[next_token_++];
      double x = 0;
      if (!parse_number(token, x)) fail(e.name + " " + std::to_string(k) + ": '" + token + "' is not a number");
      return x;
    }
    std::array<unsigned char, 8> b{};
    if (!in_.read(reinterpret_cast<char*>(b.data()), size)) truncated(e, k);
    if (format_ == PlyFormat::BinaryBig) std::reverse(b.begin(), b.begin() + size);
    if (is_float) {
      if (size == 4) {
        float f;
        std::memcpy(&f, b.data(), 4);
        return f;
      }
      double d;
      std::memcpy(&d, b.data(), 8);
      return d;
    }
    std::uint64_t u = 0;
    for (int i = size - 1; i >= 0; --i) u = (u << 8) | b[i];
    if (is_signed && (b[size - 1] & 0x80)) return static_cast<double>(u) - static_cast<double>(std::uint64_t{1} << (8 * size));
    return static_cast<double>(u);
  }

  void read_property(const PlyElement& e, unsigned long long k, const PlyProperty& p) {
    if (!p.list) {
      next_value(e, k, p.size, p.is_signed, p.is_float);
      return;
    }
    const double n = next_value(e, k, p.count_size, p.count_signed, false);
    if (!(n >= 0) || n != static_cast<double>(static_cast<long long>(n)))
      fail(e.name + " " + std::to_string(k) + ": list length " + std::to_string(n) + " is not a count");
    // assimp takes a face of no vertices for a polygon, and its triangulation then aborts the process.
    if (p.vertex_indices && n == 0) fail("face " + std::to_string(k) + " has no vertices");
    const unsigned long long nv = vertex_count();
    for (long long i = 0; i < static_cast<long long>(n); ++i) {
      const double v = next_value(e, k, p.size, p.is_signed, p.is_float);
      if (p.vertex_indices && !(v >= 0 && v < static_cast<double>(nv) && v == static_cast<double>(static_cast<long long>(v)))) {
        std::ostringstream msg;
        msg.precision(17);
        msg << "face " << k << " names vertex " << v << ", the file has " << nv << " vertices (0 to "
            << (nv == 0 ? 0 : nv - 1) << ")";
        fail(msg.str());
      }
    }
  }

  std::string name_;
  std::ifstream in_;
  PlyFormat format_ = PlyFormat::Ascii;
  std::vector<PlyElement> elements_;
  std::uintmax_t header_bytes_ = 0;
  std::vector<std::string> line_tokens_;  ///< ASCII: the current element's line
  std::size_t next_token_ = 0;
};

// ---- OFF ------------------------------------------------------------------------------------------

/// The next line with something on it, comments ('#' to the end of the line) removed.
/// @throw InputError (via `fail`) for a line with a control character.
template <class Fail>
bool next_data_line(std::istream& in, std::vector<std::string>& tokens, const Fail& fail) {
  std::string line;
  while (std::getline(in, line)) {
    if (const auto at = control_character(line); at != std::string::npos)
      fail(control_character_message(line, at, "a line"));
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    tokens = tokens_of(line);
    if (!tokens.empty()) return true;
  }
  return false;
}

void check_off(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return;  // the importer reports an unreadable file
  const auto fail = [&](const std::string& what) { throw InputError(name + ": " + what); };
  std::vector<std::string> t;
  if (!next_data_line(in, t, fail)) fail("an OFF file without a header");
  if (t[0].size() >= 3 && t[0].substr(t[0].size() - 3) == "OFF") {
    t.erase(t.begin());
    if (t.empty() && !next_data_line(in, t, fail)) fail("an OFF file without vertex and face counts");
  }
  long long nv = -1, nf = -1;
  if (t.size() < 2 || !parse_count(t[0], nv) || !parse_count(t[1], nf) || nv < 0 || nf < 0)
    fail("the OFF header's vertex and face counts are not counts");
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line at least 2: the counts must fit.
  const long double least = 6.0L * nv + 2.0L * nf;
  if (least > static_cast<long double>(std::filesystem::file_size(file)))
    fail("the OFF header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces, more than the " +
         std::to_string(std::filesystem::file_size(file)) + "-byte file can hold");
  for (long long v = 0; v < nv; ++v) {
    if (!next_data_line(in, t, fail))
      fail("truncated: " + std::to_string(v) + " of the " + std::to_string(nv) + " vertices the header claims");
    double x = 0;
    if (t.size() < 3 || !parse_number(t[0], x) || !parse_number(t[1], x) || !parse_number(t[2], x))
      fail("vertex " + std::to_string(v) + " is not three numbers");
  }
  for (long long f = 0; f < nf; ++f) {
    if (!next_data_line(in, t, fail))
      fail("truncated: " + std::to_string(f) + " of the " + std::to_string(nf) + " faces the header claims");
    long long n = 0;
    if (!parse_count(t[0], n) || n < 1 || static_cast<long long>(t.size()) < n + 1)
      fail("face " + std::to_string(f) + " does not list as many vertex indices as its count");
    for (long long k = 1; k <= n; ++k) {
      long long index = 0;
      if (!parse_count(t[k], index) || index < 0 || index >= nv)
        fail("face " + std::to_string(f) + " names vertex '" + t[k] + "', the file has " + std::to_string(nv) +
             " vertices");
    }
  }
}

}  // namespace

void check_mesh_file_structure(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return;  // the importer says why it cannot read it
  const std::string ext = lower(file.extension().string());
  if (ext == ".ply") PlyChecker(file).run();
  else if (ext == ".off") check_off(file);
}

}  // namespace vcrf
