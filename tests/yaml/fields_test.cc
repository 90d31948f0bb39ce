#include "agpush/yaml/fields.h"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace agpush::yaml {
namespace {

struct Lens {
  double focal = 4.0;
  int count = 2;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::string label = "a";
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(focal));
    a->Visit(AGPUSH_NVP(count));
    a->Visit(AGPUSH_NVP(offset));
    a->Visit(AGPUSH_NVP(label));
  }
  void Validate() const {
    if (focal <= 0) throw std::invalid_argument("focal must be > 0");
  }
};

struct Rig {
  Lens lens;
  bool on = false;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(lens));
    a->Visit(AGPUSH_NVP(on));
  }
};

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReadFields, ReadsListedKeysKeepsTheOthersAndValidates) {
  const YamlReader r("f.yaml");
  Rig rig;
  ReadFields(r, ParseYaml("on: true\nlens: {focal: 2.5, offset: [0, 1, 2]}\n", "f.yaml"), "rig", &rig);
  EXPECT_TRUE(rig.on);
  EXPECT_EQ(rig.lens.focal, 2.5);
  EXPECT_EQ(rig.lens.count, 2);
  EXPECT_EQ(rig.lens.offset, Eigen::Vector3d(0, 1, 2));
  EXPECT_EQ(ErrorOf([&] { ReadFields(r, ParseYaml("lens:\n  zoom: 2\n", "f.yaml"), "rig", &rig); }),
            "f.yaml:2: unknown key 'zoom' in rig: lens (allowed: focal, count, offset, label)");
  EXPECT_EQ(ErrorOf([&] { ReadFields(r, ParseYaml("lens: {focal: 0}\n", "f.yaml"), "rig", &rig); }),
            "f.yaml:1: rig: lens: focal must be > 0");
  EXPECT_EQ(ErrorOf([&] { ReadFields(r, ParseYaml("lens: {count: 1.5}\n", "f.yaml"), "rig", &rig); }),
            "f.yaml:1: rig: lens: count: '1.5' is not an integer");
}

TEST(WriteFields, WritesEveryFieldOrOnlyTheChangedOnes) {
  Rig rig;
  rig.lens.focal = 0.1;
  EXPECT_EQ(YAML::Dump(WriteFields(rig)), "lens:\n  focal: 0.1\n  count: 2\n  offset: [0, 0, 0]\n  label: a\non: false");
  EXPECT_EQ(YAML::Dump(WriteChangedFields(rig.lens, Lens{}, {})), "focal: 0.1");
  EXPECT_EQ(YAML::Dump(WriteChangedFields(rig.lens, Lens{}, {"label"})), "focal: 0.1\nlabel: a");
  Rig back;
  ReadFields(YamlReader("w"), ParseYaml(YAML::Dump(WriteFields(rig)), "w"), "rig", &back);
  EXPECT_EQ(back.lens.focal, 0.1);
}

}  // namespace
}  // namespace agpush::yaml
