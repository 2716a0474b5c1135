// The JSON feature report against its documentation (docs/report-schema.md): the tables of the
// document are parsed and real reports of the binary are checked against them in both
// directions — every required field present with its documented type, every field present
// documented — so the document and the code cannot drift apart silently.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {

using nlohmann::json;
using namespace isocurate::testing;

struct FieldDoc {
  std::string name, type, required;
  bool isRequired() const { return required == "yes"; }
  /// `<step> (unregularized attempt)`: a placeholder in angle brackets matches any text.
  bool matches(const std::string& key) const {
    if (name.find('<') == std::string::npos) return key == name;
    const std::string pattern = std::regex_replace(name, std::regex("<[^>]*>"), "\x01");
    std::string re;
    for (char c : pattern) {
      if (c == '\x01') re += ".+";
      else if (std::string(".^$|()[]{}*+?\\").find(c) != std::string::npos) re += std::string("\\") + c;
      else re += c;
    }
    return std::regex_match(key, std::regex(re));
  }
};

struct SchemaDoc {
  std::string schema;
  int version = -1;
  std::vector<std::string> paths;  // in document order
  std::map<std::string, std::vector<FieldDoc>> objects;
};

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  return s;
}

SchemaDoc parseSchemaDoc(const std::string& text) {
  SchemaDoc d;
  std::smatch m;
  if (std::regex_search(text, m, std::regex(R"(Schema name: \*\*([^*]+)\*\*)"))) d.schema = m[1];
  if (std::regex_search(text, m, std::regex(R"(Current version: \*\*(\d+)\*\*)"))) d.version = std::stoi(m[1]);
  std::istringstream in(text);
  std::string line, path;
  const std::regex heading(R"(^## Object `([^`]+)`\s*$)");
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, heading)) {
      path = m[1];
      d.paths.push_back(path);
      continue;
    }
    if (line.rfind("## ", 0) == 0) path.clear();
    if (path.empty() || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(trim(cell));
    if (cells.size() < 5) continue;
    d.objects[path].push_back({unquote(cells[0]), unquote(cells[1]), unquote(cells[3])});
  }
  return d;
}

/// Whether a JSON value has a documented type: integer, number, boolean, string, object, vec3,
/// T[] (array of T), number[N] (array of N numbers).
bool hasType(const json& v, const std::string& type) {
  if (type.size() > 2 && type.compare(type.size() - 2, 2, "[]") == 0) {
    if (!v.is_array()) return false;
    const std::string inner = type.substr(0, type.size() - 2);
    for (const json& e : v)
      if (!hasType(e, inner)) return false;
    return true;
  }
  std::smatch m;
  if (std::regex_match(type, m, std::regex(R"((\w+)\[(\d+)\])"))) {
    if (!v.is_array() || v.size() != std::stoul(m[2])) return false;
    for (const json& e : v)
      if (!hasType(e, m[1])) return false;
    return true;
  }
  if (type == "vec3") return hasType(v, "number[3]");
  if (type == "integer") return v.is_number_integer();
  if (type == "number") return v.is_number();
  if (type == "boolean") return v.is_boolean();
  if (type == "string") return v.is_string();
  if (type == "object") return v.is_object();
  ADD_FAILURE() << "unknown type '" << type << "' in the schema document";
  return false;
}

/// The objects at a documented path: "$", "$.surface", "$.features[]", "$.features[].mouths[]".
std::vector<const json*> objectsAt(const json& root, const std::string& path) {
  std::vector<const json*> current{&root};
  std::istringstream segments(path.substr(1));
  std::string seg;
  std::getline(segments, seg, '.');  // the empty text before the first '.'
  while (std::getline(segments, seg, '.')) {
    const bool array = seg.size() > 2 && seg.compare(seg.size() - 2, 2, "[]") == 0;
    const std::string key = array ? seg.substr(0, seg.size() - 2) : seg;
    std::vector<const json*> next;
    for (const json* o : current) {
      if (!o->is_object() || !o->contains(key)) continue;
      const json& v = (*o)[key];
      if (array)
        for (const json& e : v) next.push_back(&e);
      else
        next.push_back(&v);
    }
    current = std::move(next);
  }
  return current;
}

class ReportSchema : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    doc_ = new SchemaDoc(parseSchemaDoc(readText(fs::path(ISOCURATE_SOURCE_DIR) / "docs/report-schema.md")));
  }
  static void TearDownTestSuite() { delete doc_; }

  /// Checks a report against every documented object; counts the objects checked per path.
  void check(const json& report, const std::string& what) {
    for (const std::string& path : doc_->paths) {
      const std::vector<FieldDoc>& fields = doc_->objects[path];
      for (const json* o : objectsAt(report, path)) {
        ++checked_[path];
        ASSERT_TRUE(o->is_object()) << what << ": " << path << " is not an object";
        for (const FieldDoc& f : fields) {
          if (!o->contains(f.name)) {
            EXPECT_FALSE(f.isRequired()) << what << ": required " << path << "." << f.name << " missing";
            continue;
          }
          EXPECT_TRUE(hasType((*o)[f.name], f.type))
              << what << ": " << path << "." << f.name << " is not " << f.type << ": " << (*o)[f.name].dump().substr(0, 200);
        }
        for (const auto& [key, value] : o->items()) {
          const bool documented =
              std::any_of(fields.begin(), fields.end(), [&](const FieldDoc& f) { return f.matches(key); });
          EXPECT_TRUE(documented) << what << ": " << path << "." << key << " is not in docs/report-schema.md";
        }
      }
    }
  }

  static SchemaDoc* doc_;
  std::map<std::string, int> checked_;
};

SchemaDoc* ReportSchema::doc_ = nullptr;

TEST_F(ReportSchema, TheDocumentIsComplete) {
  EXPECT_EQ(doc_->schema, "isocurate-features");
  EXPECT_EQ(doc_->version, kFeatureReportVersion);
  ASSERT_GE(doc_->paths.size(), 10u);
  std::set<std::string> paths(doc_->paths.begin(), doc_->paths.end());
  EXPECT_EQ(paths.size(), doc_->paths.size()) << "an object documented twice";
  for (const std::string& path : doc_->paths) {
    ASSERT_FALSE(doc_->objects[path].empty()) << path << " has no fields";
    for (const FieldDoc& f : doc_->objects[path]) {
      EXPECT_FALSE(f.required.empty()) << path << "." << f.name;
      // Every nested object has its own table.
      if (f.type == "object") EXPECT_TRUE(paths.count(path + "." + f.name)) << path << "." << f.name;
      if (f.type == "object[]") EXPECT_TRUE(paths.count(path + "." + f.name + "[]")) << path << "." << f.name;
    }
  }
  // What the issue asks every feature to carry.
  for (const char* name : {"type", "mouths", "volume", "noise"}) {
    const auto& fs = doc_->objects["$.features[]"];
    EXPECT_TRUE(std::any_of(fs.begin(), fs.end(), [&](const FieldDoc& f) { return f.name == name && f.isRequired(); }))
        << name;
  }
  const auto& ms = doc_->objects["$.features[].mouths[]"];
  for (const char* name : {"area", "opening_radius"})
    EXPECT_TRUE(std::any_of(ms.begin(), ms.end(), [&](const FieldDoc& f) { return f.name == name && f.isRequired(); }))
        << name;
}

TEST_F(ReportSchema, ReportsMatchTheDocument) {
  TempDir dir("isocurate_schema");
  // A model (lining atoms and residues, a tunnel with its van der Waals profile).
  const RunResult grm = runCli("features " + std::string(ISOCURATE_SAMPLE_DIR) + "/1GRM.pdb --json", dir);
  ASSERT_EQ(grm.status, 0) << grm.err;
  const json g = json::parse(grm.out);  // stdout holds the report and nothing else
  EXPECT_EQ(g["schema"], doc_->schema);
  EXPECT_EQ(g["version"], doc_->version);
  ASSERT_FALSE(g["features"].empty());
  check(g, "1GRM features");

  // A map with a chamber-less tunnel (a thin torus), and a curation report of a hollow ball
  // (a void with no mouth, filled).
  const fs::path torus = dir / "torus.mrc", hollow = dir / "hollow.mrc", report = dir / "curate.json";
  ASSERT_EQ(runCli("synth torus --size 12 -q -o " + torus.string(), dir).status, 0);
  ASSERT_EQ(runCli("synth hollow-ball --size 10 -q -o " + hollow.string(), dir).status, 0);
  const RunResult tor = runCli("features " + torus.string() + " --iso 0 --json", dir);
  ASSERT_EQ(tor.status, 0) << tor.err;
  const json t = json::parse(tor.out);
  ASSERT_FALSE(t["chamberless_tunnels"].empty());
  check(t, "torus features");
  const RunResult cur = runCli("curate " + hollow.string() + " --iso 0 --fill 1 -q --report " + report.string(), dir);
  ASSERT_EQ(cur.status, 0) << cur.err;
  const json c = json::parse(readText(report));
  ASSERT_TRUE(c.contains("curation"));
  check(c, "hollow-ball curate --report");

  // Every documented object was seen in a real report, so none of the tables goes unchecked.
  for (const std::string& path : doc_->paths) EXPECT_GT(checked_[path], 0) << path << " never checked";
}

}  // namespace
}  // namespace isocurate
