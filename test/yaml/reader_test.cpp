// The shared YAML reader (common/include/iq/yaml/reader.hpp): every getter, every range check,
// unknown and repeated keys, line numbers, missing files and syntax errors.
#include "iq/yaml/reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace iq::yaml {
namespace {

/// The what() of the Error `f` throws ("" if it throws nothing).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* const kDoc =
    "name: demo\n"            // 1
    "count: 3\n"              // 2
    "ratio: 0.5\n"            // 3
    "flag: true\n"            // 4
    "seed: 18446744073709551615\n"  // 5
    "goal: [1.5, -2]\n"       // 6
    "list: [a, b]\n"          // 7
    "nested:\n"               // 8
    "  inner:\n"              // 9
    "    x: 1\n"              // 10
    "    bad: abc\n"          // 11
    "robots:\n"               // 12
    "  - {id: r1}\n"          // 13
    "  - {id: r2, v: -1}\n";  // 14

Node Doc() { return LoadString(kDoc, "doc.yaml"); }

TEST(YamlReader, TypedGetters) {
  const Node d = Doc();
  EXPECT_EQ(d.Get<std::string>("name"), "demo");
  EXPECT_EQ(d.Get<int>("count"), 3);
  EXPECT_EQ(d.Get<unsigned>("count"), 3u);
  EXPECT_DOUBLE_EQ(d.Get<double>("ratio"), 0.5);
  EXPECT_DOUBLE_EQ(d.Get<double>("count"), 3.0);
  EXPECT_TRUE(d.Get<bool>("flag"));
  EXPECT_EQ(d.Get<unsigned long>("seed"), 18446744073709551615ul);
  const auto g = d["goal"].Numbers<2>("[x, y]");
  EXPECT_DOUBLE_EQ(g[0], 1.5);
  EXPECT_DOUBLE_EQ(g[1], -2.0);
  EXPECT_EQ(d["list"].StringList(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(d["goal"].NumberList().size(), 2u);
  EXPECT_EQ(d["nested"]["inner"].Get<int>("x"), 1);
  EXPECT_EQ(d["robots"].Items().size(), 2u);
  EXPECT_EQ(d["robots"].Items()[1].Get<std::string>("id"), "r2");
  EXPECT_EQ(d["nested"]["inner"].Entries().size(), 2u);
  EXPECT_EQ(d["nested"]["inner"].Entries()[1].first, "bad");
}

TEST(YamlReader, OptionalGettersUseTheFallbackOnlyWhenAbsent) {
  const Node d = Doc();
  EXPECT_EQ(d.Get<int>("missing", 7), 7);
  EXPECT_EQ(d.Get<int>("count", 7), 3);
  EXPECT_FALSE(d.Opt<double>("missing"));
  EXPECT_DOUBLE_EQ(*d.Opt<double>("ratio"), 0.5);
  double v = 9;
  EXPECT_FALSE(d.Read("missing", &v));
  EXPECT_DOUBLE_EQ(v, 9);
  EXPECT_TRUE(d.Read("ratio", &v));
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_TRUE(d.Has("name"));
  EXPECT_FALSE(d.Has("nope"));
  EXPECT_FALSE(d["nope"]["deeper"]);  // absent all the way down, no throw
  EXPECT_TRUE(d["nope"].Items().empty());
  // An optional key that is present but wrong still fails.
  EXPECT_NE(ErrorOf([&] { d["nested"]["inner"].Get<double>("bad", 1.0); }).find("doc.yaml:11: key 'nested.inner.bad': must be a number (got 'abc')"),
            std::string::npos);
}

TEST(YamlReader, WrongTypesNameFileLineAndKey) {
  const Node d = Doc();
  EXPECT_EQ(ErrorOf([&] { d.Get<int>("ratio"); }), "doc.yaml:3: key 'ratio': must be an integer (got '0.5')");
  EXPECT_EQ(ErrorOf([&] { d.Get<double>("name"); }), "doc.yaml:1: key 'name': must be a number (got 'demo')");
  EXPECT_EQ(ErrorOf([&] { d.Get<bool>("name"); }), "doc.yaml:1: key 'name': must be true or false (got 'demo')");
  EXPECT_EQ(ErrorOf([&] { d.Get<std::string>("goal"); }), "doc.yaml:6: key 'goal': must be a string (got a list)");
  EXPECT_EQ(ErrorOf([&] { d.Get<unsigned>("goal"); }),
            "doc.yaml:6: key 'goal': must be a non-negative integer (got a list)");
  EXPECT_EQ(ErrorOf([&] { d["robots"][1].Get<unsigned>("v"); }),
            "doc.yaml:14: key 'robots[1].v': must be a non-negative integer (got '-1')");
  EXPECT_EQ(ErrorOf([&] { d["list"].NumberList(); }), "doc.yaml:7: key 'list[0]': must be a number (got 'a')");
  EXPECT_EQ(ErrorOf([&] { d["name"].Items(); }), "doc.yaml:1: key 'name': must be a list (got 'demo')");
  EXPECT_EQ(ErrorOf([&] { d["name"].ExpectMap(); }), "doc.yaml:1: key 'name': must be a map (got 'demo')");
  EXPECT_EQ(ErrorOf([&] { LoadString("x: .nan\n", "s").Get<double>("x"); }),
            "s:1: key 'x': must be a finite number (got '.nan')");
  EXPECT_EQ(ErrorOf([&] { LoadString("x: 99999999999\n", "s").Get<int>("x"); }),
            "s:1: key 'x': integer out of range (got '99999999999')");
}

TEST(YamlReader, MissingKeyIsReportedAtItsMap) {
  const Node d = Doc();
  EXPECT_EQ(ErrorOf([&] { d["nested"]["inner"].Get<double>("y"); }), "doc.yaml:10: key 'nested.inner.y': missing");
  EXPECT_EQ(ErrorOf([&] { d["robots"][0].Required("config"); }), "doc.yaml:13: key 'robots[0].config': missing");
  EXPECT_EQ(ErrorOf([&] { d.Get<int>("absent"); }), "doc.yaml:1: key 'absent': missing");
}

TEST(YamlReader, RangeChecks) {
  const Node n = LoadString("a: 0\nb: 1.5\nc: -2\nd: 171\ne: 5\n", "r.yaml");
  EXPECT_EQ(ErrorOf([&] { n.Get<double>("a", Range::Positive()); }), "r.yaml:1: key 'a': must be > 0 (got '0')");
  EXPECT_DOUBLE_EQ(n.Get<double>("a", Range::NonNegative()), 0.0);
  EXPECT_EQ(ErrorOf([&] { n.Get<double>("c", Range::NonNegative()); }), "r.yaml:3: key 'c': must be >= 0 (got '-2')");
  EXPECT_EQ(ErrorOf([&] { n.Get<double>("b", Range::Closed(0, 1)); }), "r.yaml:2: key 'b': must be in [0, 1] (got '1.5')");
  EXPECT_DOUBLE_EQ(n.Get<double>("b", Range::Closed(0, 1.5)), 1.5);
  EXPECT_EQ(ErrorOf([&] { n.Get<double>("d", Range::Open(0, 171)); }), "r.yaml:4: key 'd': must be in (0, 171) (got '171')");
  EXPECT_EQ(ErrorOf([&] { n.Get<double>("a", Range::LeftOpen(0, 1)); }), "r.yaml:1: key 'a': must be in (0, 1] (got '0')");
  EXPECT_EQ(ErrorOf([&] { n.Get<double>("b", Range::RightOpen(0, 1.5)); }),
            "r.yaml:2: key 'b': must be in [0, 1.5) (got '1.5')");
  EXPECT_EQ(ErrorOf([&] { n.Get<int>("e", Range::AtMost(4)); }), "r.yaml:5: key 'e': must be <= 4 (got '5')");
  EXPECT_EQ(ErrorOf([&] { n.Get<int>("c", Range::AtLeast(1)); }), "r.yaml:3: key 'c': must be >= 1 (got '-2')");
  EXPECT_EQ(n.Get<int>("e", Range::Closed(1, 100)), 5);
  EXPECT_EQ(n.Get<unsigned>("e", 1u, Range::Closed(1, 5)), 5u);
  EXPECT_EQ(n.Get<int>("zz", 3, Range::Closed(1, 5)), 3);  // the fallback is not range checked
  EXPECT_EQ(ErrorOf([&] { n.Opt<double>("c", Range::Positive()); }), "r.yaml:3: key 'c': must be > 0 (got '-2')");
  EXPECT_TRUE(Range().Describe().empty());
  EXPECT_TRUE(Range().Contains(-1e300));
}

TEST(YamlReader, NamesFromASet) {
  const Node n = LoadString("mode: stop\nbad: fly\n", "m.yaml");
  EXPECT_EQ(n["mode"].OneOf({"stop", "garbage", "die"}), "stop");
  EXPECT_EQ(ErrorOf([&] { n["bad"].OneOf({"stop", "garbage", "die"}); }),
            "m.yaml:2: key 'bad': must be one of 'stop', 'garbage' or 'die' (got 'fly')");
  EXPECT_EQ(ErrorOf([&] { n["bad"].OneOf({"stop"}); }), "m.yaml:2: key 'bad': must be 'stop' (got 'fly')");
}

TEST(YamlReader, FixedLengthNumberLists) {
  const Node n = LoadString("p: [1, 2]\nq: [1, 2, 3]\nr: [1, x]\ns: 4\nc: [0.5, 2, 0]\n", "v.yaml");
  EXPECT_EQ((n["p"].Numbers<2>("[x, y]")), (std::array<double, 2>{1, 2}));
  EXPECT_EQ(ErrorOf([&] { n["q"].Numbers<2>("[x, y]"); }), "v.yaml:2: key 'q': must be [x, y]");
  EXPECT_EQ(ErrorOf([&] { n["s"].Numbers<2>("[x, y]"); }), "v.yaml:4: key 's': must be [x, y]");
  EXPECT_EQ(ErrorOf([&] { n["r"].Numbers<2>("[x, y]"); }), "v.yaml:3: key 'r[1]': must be a number (got 'x')");
  EXPECT_EQ(ErrorOf([&] { n["c"].Numbers<3>("[r, g, b]", Range::Closed(0, 1)); }),
            "v.yaml:5: key 'c[1]': must be in [0, 1] (got '2')");
}

TEST(YamlReader, UnknownAndRepeatedKeys) {
  const Node n = LoadString("name: a\nrobts: []\n", "k.yaml");
  EXPECT_EQ(ErrorOf([&] { n.CheckKeys({"name", "robots"}, "scenario"); }),
            "k.yaml:2: unknown key 'robts' in scenario (allowed: name, robots)");
  EXPECT_EQ(ErrorOf([&] { n.CheckKeys({"name", "robots"}); }),
            "k.yaml:2: unknown key 'robts' in the file (allowed: name, robots)");
  const Node nested = LoadString("a:\n  b: 1\n  c: 2\n", "k.yaml");
  EXPECT_EQ(ErrorOf([&] { nested["a"].CheckKeys({"b"}); }), "k.yaml:3: unknown key 'c' in a (allowed: b)");
  EXPECT_EQ(ErrorOf([&] { LoadString("a: 1\nb: 2\na: 3\n", "d.yaml").CheckKeys({"a", "b"}); }),
            "d.yaml:3: key 'a' given twice in the file (first at line 1)");
  const Node under = LoadString("_note: x\ntasks: []\n", "u.yaml");
  EXPECT_NO_THROW(under.CheckKeys({"tasks"}, "", true));
  EXPECT_NE(ErrorOf([&] { under.CheckKeys({"tasks"}); }).find("unknown key '_note'"), std::string::npos);
  EXPECT_EQ(ErrorOf([&] { LoadString("- 1\n", "l.yaml").CheckKeys({"a"}, "world"); }),
            "l.yaml:1: world must be a map (got a list)");
  EXPECT_EQ(ErrorOf([&] { LoadString("[1]: x\n", "l.yaml").CheckKeys({"a"}, "world"); }),
            "l.yaml:1: a key of world is not a string");
}

TEST(YamlReader, NamedNodesAndErrorFields) {
  const Node d = Doc();
  const Node r = d["robots"][0].Named("robot 'r1'");
  try {
    r.Get<double>("pose");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "doc.yaml:13: key 'robot 'r1'.pose': missing");
    EXPECT_EQ(e.file(), "doc.yaml");
    EXPECT_EQ(e.line(), 13);
    EXPECT_EQ(e.message(), "key 'robot 'r1'.pose': missing");
  }
  EXPECT_EQ(ErrorOf([&] { d["goal"].Fail("custom problem"); }), "doc.yaml:6: custom problem");
  EXPECT_EQ(d["goal"].Where(), "doc.yaml:6");
  EXPECT_EQ(Location("f", 0), "f");
  EXPECT_EQ(std::string(Error("f", 0, "m").what()), "f: m");
}

TEST(YamlReader, LinesAreOneBasedAcrossFlowAndBlockStyles) {
  const Node n = LoadString("\n\n# comment\na:\n  - {x: 1}\n  -\n    x: oops\n", "l.yaml");
  EXPECT_EQ(n["a"][0]["x"].line(), 5);
  EXPECT_EQ(ErrorOf([&] { n["a"][1].Get<int>("x"); }), "l.yaml:7: key 'a[1].x': must be an integer (got 'oops')");
}

TEST(YamlReader, MissingFilesAndSyntaxErrors) {
  EXPECT_EQ(ErrorOf([] { LoadFile("/nonexistent/dir/x.yaml"); }), "/nonexistent/dir/x.yaml: cannot open the file");
  EXPECT_EQ(ErrorOf([] { LoadFile("/tmp"); }), "/tmp: cannot open the file (a directory)");
  const std::string path = (std::filesystem::temp_directory_path() / "iq_yaml_reader_syntax.yaml").string();
  {
    std::ofstream f(path);
    f << "a: 1\nb: {c: 2\nd: 3\n";
  }
  const std::string e = ErrorOf([&] { LoadFile(path); });
  EXPECT_EQ(e.rfind(path + ":", 0), 0u) << e;
  EXPECT_NE(e.find(": YAML syntax error: "), std::string::npos) << e;
  EXPECT_EQ(e.find(path + ":0:"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([] { LoadString("a: [1, 2\n", "inject"); }).find("inject:"), std::string::npos);
  {
    std::ofstream f(path);
    f << "a: 1\nb: [2, 3]\n";
  }
  EXPECT_EQ(LoadFile(path)["b"].line(), 2);
  EXPECT_EQ(LoadFile(path).file(), path);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace iq::yaml
