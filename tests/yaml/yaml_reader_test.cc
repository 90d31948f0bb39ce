#include "agpush/yaml/yaml_reader.h"

#include <gtest/gtest.h>

#include <functional>

namespace agpush::yaml {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ErrorsNameFileAndLine) {
  const YAML::Node n = ParseYaml("a: 1\nb:\n  c: x\n  d: [1, 2]\n", "s.yaml");
  const YamlReader r("s.yaml");
  EXPECT_EQ(ErrorOf([&] { r.CheckKeys(n, {"a"}, "the scenario"); }),
            "s.yaml:2: unknown key 'b' in the scenario (allowed: a)");
  EXPECT_EQ(ErrorOf([&] { r.Number(n["b"]["c"], "b", "c"); }), "s.yaml:3: b: c: 'x' is not a number");
  EXPECT_EQ(ErrorOf([&] { r.Vector3(n["b"]["d"], "b", "d"); }), "s.yaml:4: b: d must be a list of 3 numbers");
  EXPECT_EQ(ErrorOf([&] { r.Required(n["b"], "e", "b"); }), "s.yaml:3: b: missing key 'e'");
  EXPECT_EQ(ErrorOf([&] { r.Scalar<int>(ParseYaml("1.5", "s.yaml"), "n", "count"); }),
            "s.yaml:1: n: count: '1.5' is not an integer");
  EXPECT_EQ(ErrorOf([&] { r.CheckKeys(ParseYaml("a: 1\na: 2\n", "s.yaml"), {"a"}, "m"); }),
            "s.yaml:2: duplicate key 'a' in m");
  EXPECT_EQ(r.Number(n["a"], "", "a"), 1.0);
}

TEST(YamlReader, WholeNumbersAreDecimalAndInRange) {
  const YamlReader r("s.yaml");
  const auto seed = [&](const char* text) { return r.Scalar<std::uint64_t>(ParseYaml(text, "s.yaml"), "the scenario", "seed"); };
  EXPECT_EQ(seed("18446744073709551615"), 18446744073709551615u);
  EXPECT_EQ(ErrorOf([&] { seed("-1"); }), "s.yaml:1: the scenario: seed: '-1' is out of range [0, 18446744073709551615]");
  EXPECT_EQ(ErrorOf([&] { seed("18446744073709551616"); }),
            "s.yaml:1: the scenario: seed: '18446744073709551616' is out of range [0, 18446744073709551615]");
  EXPECT_EQ(ErrorOf([&] { seed("0x10"); }), "s.yaml:1: the scenario: seed: '0x10' is not an integer");
  EXPECT_EQ(ErrorOf([&] { seed("7.0"); }), "s.yaml:1: the scenario: seed: '7.0' is not an integer");
  EXPECT_EQ(ErrorOf([&] { r.Scalar<int>(ParseYaml("3000000000", "s.yaml"), "evaluate", "trees"); }),
            "s.yaml:1: evaluate: trees: '3000000000' is out of range [-2147483648, 2147483647]");
}

TEST(YamlReader, SyntaxErrorsNameTheLine) {
  EXPECT_EQ(ErrorOf([] { ParseYaml("a: [1, 2\nb: 3\n", "bad.yaml"); }).rfind("bad.yaml:", 0), 0u);
  EXPECT_NE(ErrorOf([] { ParseYaml("a: [1, 2\nb: 3\n", "bad.yaml"); }).find("YAML syntax error"), std::string::npos);
}


}  // namespace
}  // namespace agpush::yaml
