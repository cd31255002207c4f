// STL parsing from memory (wall/stl_file.hpp: parseStl). Plain parsing: CGAL's soup reader cannot tell
// which `solid` block a triangle came from, and the surface id is what carries a wettability. Input is
// untrusted (CAD exports of every quality, hand edits): every fault is an StlError naming the file and
// the line or triangle, and nothing is allocated from a count the file has not backed with bytes.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "wall/stl_file.hpp"

namespace wall {

namespace {

constexpr std::size_t kBinaryHeader = 84, kBinaryRecord = 50;

std::string where(const std::filesystem::path& file) { return "STL file '" + file.string() + "'"; }

// A token as it may appear in a message: control and non-ASCII bytes escaped, long ones cut.
std::string printable(std::string_view token) {
  constexpr std::size_t kShown = 40;
  std::string out;
  for (const char ch : token.substr(0, kShown)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    }
  }
  if (token.size() > kShown) out += "...";
  return out;
}

TriangleSoup parseBinary(std::string_view bytes, const std::filesystem::path& file, std::uint32_t count) {
  TriangleSoup soup;
  soup.surfaceNames.push_back(file.stem().string());
  soup.vertices.reserve(3 * static_cast<std::size_t>(count));  // the byte count vouches for it
  soup.triangles.reserve(count);
  soup.surface.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t at = kBinaryHeader + kBinaryRecord * static_cast<std::size_t>(t);
    float v[12];  // normal (ignored: recomputed from the vertices) and three vertices
    std::memcpy(v, bytes.data() + at, sizeof v);
    sph::Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = sph::Vec3(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
      if (!p[k].allFinite())
        throw StlError(where(file) + ": triangle " + std::to_string(t) + " (byte " + std::to_string(at) + ") vertex " +
                       std::to_string(k) + " is not finite (NaN or infinity)");
    }
    soup.add(p[0], p[1], p[2], 0);
  }
  return soup;
}

// Whitespace-separated words of one line.
class Words {
 public:
  explicit Words(std::string_view line) : rest_(line) {}
  std::string_view next() {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
    while (!rest_.empty() && isSpace(rest_.front())) rest_.remove_prefix(1);
    std::size_t n = 0;
    while (n < rest_.size() && !isSpace(rest_[n])) ++n;
    const std::string_view word = rest_.substr(0, n);
    rest_.remove_prefix(n);
    return word;
  }
  //! What is left after the words read so far, without surrounding blanks.
  std::string_view remainder() {
    while (!rest_.empty() && std::isspace(static_cast<unsigned char>(rest_.front()))) rest_.remove_prefix(1);
    while (!rest_.empty() && std::isspace(static_cast<unsigned char>(rest_.back()))) rest_.remove_suffix(1);
    return rest_;
  }

 private:
  std::string_view rest_;
};

class AsciiParser {
 public:
  AsciiParser(std::string_view text, const std::filesystem::path& file) : text_(text), file_(file) {}

  TriangleSoup parse() {
    for (std::size_t start = 0; start < text_.size();) {
      std::size_t end = text_.find('\n', start);
      if (end == std::string_view::npos) end = text_.size();
      ++line_;
      Words words(text_.substr(start, end - start));
      start = end + 1;
      const std::string_view word = words.next();
      if (word.empty()) continue;
      // Keywords in any case: exporters write "SOLID", "Facet Normal" as well as the standard's lower case.
      std::string key(word);
      std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      statement(key, word, words);
    }
    if (facetLine_) throw StlError(where(file_) + ": ends inside the facet that starts on line " + std::to_string(facetLine_));
    if (solid_ >= 0)
      throw StlError(where(file_) + ": ends inside solid '" + soup_.surfaceNames[static_cast<std::size_t>(solid_)] +
                     "' (missing 'endsolid')");
    // An empty block among others would be a surface without area that still asks for a contact angle.
    // (A file with no facets at all is parseStl's "contains no triangles".)
    if (emptySolidLine_ && soup_.size() > 0)
      throw StlError(where(file_) + ", line " + std::to_string(emptySolidLine_) + ": solid '" +
                     printable(soup_.surfaceNames[static_cast<std::size_t>(emptySolid_)]) + "' has no facets");
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw StlError(where(file_) + ", line " + std::to_string(line_) + ": " + what);
  }

  void statement(std::string_view key, std::string_view asWritten, Words& words) {
    if (key == "solid") {
      if (solid_ >= 0) fail("'solid' inside solid '" + soup_.surfaceNames[static_cast<std::size_t>(solid_)] + "' (missing 'endsolid')");
      const std::string name(words.remainder());
      soup_.surfaceNames.push_back(name.empty() ? file_.stem().string() + "_" + std::to_string(soup_.surfaceNames.size()) : name);
      solid_ = static_cast<int>(soup_.surfaceNames.size()) - 1;
      solidLine_ = line_;
      facetsInSolid_ = 0;
    } else if (key == "endsolid") {
      if (solid_ < 0) fail("'endsolid' without 'solid'");
      if (facetLine_) fail("'endsolid' inside the facet that starts on line " + std::to_string(facetLine_));
      if (facetsInSolid_ == 0 && !emptySolidLine_) emptySolidLine_ = solidLine_, emptySolid_ = solid_;
      solid_ = -1;
    } else if (key == "facet") {
      if (solid_ < 0) fail("'facet' outside any solid");
      if (facetLine_) fail("'facet' inside the facet that starts on line " + std::to_string(facetLine_));
      facetLine_ = line_;
      vertexCount_ = 0;
    } else if (key == "outer" || key == "endloop") {
      if (!facetLine_) fail("'" + std::string(key) + "' outside a facet");
    } else if (key == "vertex") {
      if (!facetLine_) fail("'vertex' outside a facet");
      if (vertexCount_ == 3) fail("a facet with more than three vertices");
      sph::Vec3& p = vertex_[vertexCount_++];
      for (int k = 0; k < 3; ++k) p[k] = coordinate(words.next());
      if (const auto extra = words.next(); !extra.empty()) fail("unexpected '" + printable(extra) + "' after the vertex's three numbers");
    } else if (key == "endfacet") {
      if (!facetLine_) fail("'endfacet' without 'facet'");
      if (vertexCount_ != 3)
        fail("the facet that starts on line " + std::to_string(facetLine_) + " has " + std::to_string(vertexCount_) + " vertices, not 3");
      soup_.add(vertex_[0], vertex_[1], vertex_[2], solid_);
      ++facetsInSolid_;
      facetLine_ = 0;
    } else {
      fail("unexpected '" + printable(asWritten) + "'");
    }
  }

  double coordinate(std::string_view word) const {
    if (word.empty()) fail("a vertex needs three numbers");
    std::string_view digits = word;
    if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);  // from_chars takes no '+'
    double value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) fail("vertex coordinate '" + printable(word) + "' is out of range");
    if (error != std::errc() || end != digits.data() + digits.size()) fail("vertex coordinate '" + printable(word) + "' is not a number");
    if (!std::isfinite(value)) fail("vertex coordinate '" + printable(word) + "' is not finite");
    return value;
  }

  std::string_view text_;
  const std::filesystem::path& file_;
  TriangleSoup soup_;
  int line_ = 0, solid_ = -1, solidLine_ = 0, facetLine_ = 0, vertexCount_ = 0, emptySolidLine_ = 0, emptySolid_ = 0;
  std::size_t facetsInSolid_ = 0;
  sph::Vec3 vertex_[3];
};

// ASCII STL is text: a NUL byte means a binary file whose header starts with "solid" (its padding,
// counts and float zeros are full of them), while a stray control byte in text is the parser's to name.
bool looksLikeText(std::string_view bytes) { return bytes.substr(0, 1024).find('\0') == std::string_view::npos; }

}  // namespace

TriangleSoup parseStl(std::string_view bytes, const std::filesystem::path& file) {
  if (bytes.empty()) throw StlError(where(file) + ": is empty");
  std::uint32_t count = 0;
  if (bytes.size() >= kBinaryHeader) std::memcpy(&count, bytes.data() + 80, 4);
  const std::size_t expected = kBinaryHeader + kBinaryRecord * static_cast<std::size_t>(count);
  std::string_view text = bytes;
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // the UTF-8 byte-order mark some editors write
  const std::size_t firstWord = text.find_first_not_of(" \t\r\n");
  auto lowered = [](std::string_view word) {
    std::string w(word);
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return w;
  };
  const bool asciiStart = firstWord != std::string_view::npos && lowered(text.substr(firstWord, 5)) == "solid";
  TriangleSoup soup;
  if (bytes.size() >= kBinaryHeader && bytes.size() == expected) {
    soup = parseBinary(bytes, file, count);
  } else if (asciiStart && (bytes.size() < kBinaryHeader || looksLikeText(bytes))) {
    soup = AsciiParser(text, file).parse();
  } else if (bytes.size() < kBinaryHeader) {
    throw StlError(where(file) + ": " + std::to_string(bytes.size()) + " bytes, shorter than a binary STL header (84) and not ASCII STL");
  } else if (looksLikeText(bytes) && !asciiStart) {
    // Text that is not ASCII STL would otherwise be read as a binary header with a nonsense count.
    throw StlError(where(file) + ": text, but not ASCII STL: it must begin with 'solid NAME' (it begins with '" +
                   printable(text.substr(firstWord == std::string_view::npos ? 0 : firstWord, 20)) + "')");
  } else if ((bytes.size() - kBinaryHeader) % kBinaryRecord == 0) {
    throw StlError(where(file) + ": binary header says " + std::to_string(count) + " triangles, but the file's " +
                   std::to_string(bytes.size()) + " bytes hold " + std::to_string((bytes.size() - kBinaryHeader) / kBinaryRecord) +
                   " (the triangle count is wrong)");
  } else if (bytes.size() < expected) {
    throw StlError(where(file) + ": binary header says " + std::to_string(count) + " triangles, i.e. " + std::to_string(expected) +
                   " bytes, but the file has only " + std::to_string(bytes.size()) + " (truncated, or not an STL file)");
  } else {
    throw StlError(where(file) + ": binary header says " + std::to_string(count) + " triangles, i.e. " + std::to_string(expected) +
                   " bytes, but the file has " + std::to_string(bytes.size() - expected) +
                   " bytes more (trailing data, or not an STL file)");
  }
  if (soup.size() == 0) throw StlError(where(file) + ": contains no triangles");
  return soup;
}

}  // namespace wall
