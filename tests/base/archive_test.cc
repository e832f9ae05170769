#include "base/archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct Inner {
  double radius_m{0.3};
  std::string kind{"a"};
  void Serialize(Archive& a) {
    a.Visit("radius_m", &radius_m, Positive());
    a.VisitChoice("kind", &kind, {"a", "b"});
  }
};

struct Outer {
  double duration_s{60.0};
  int count{3};
  std::uint64_t seed{1};
  bool flag{false};
  std::string name{"x"};
  Eigen::Vector2d point{1.0, 2.0};
  std::vector<Eigen::Vector2d> polygon;
  std::vector<double> weights{0.5, 0.5};
  Inner inner;
  std::vector<Inner> items;
  void Serialize(Archive& a) {
    a.Visit("duration_s", &duration_s, Positive());
    a.Visit("count", &count, AtLeast(0));
    a.Visit("seed", &seed);
    a.Visit("flag", &flag);
    a.Visit("name", &name);
    a.Visit("point", &point);
    a.Visit("polygon", &polygon);
    a.Visit("weights", &weights, Between(0, 1));
    a.Visit("inner", &inner);
    a.Visit("items", &items);
    a.Require(count < 100, "count must stay below 100");
  }
};

TEST(ArchiveTest, EmptyDocumentKeepsDefaults) {
  const Outer o = ReadYamlText<Outer>("");
  EXPECT_EQ(o.duration_s, 60.0);
  EXPECT_EQ(o.count, 3);
  EXPECT_EQ(o.inner.kind, "a");
}

TEST(ArchiveTest, ReadsEveryKind) {
  const Outer o = ReadYamlText<Outer>(R"(
duration_s: 12.5
count: 7
seed: 18446744073709551615
flag: true
name: hall
point: [3, -4]
polygon: [[0, 0], [1, 0], [1, 1]]
weights: [0.1, 0.9, 0.0]
inner: {radius_m: 0.5, kind: b}
items:
  - {radius_m: 1}
  - {kind: b}
)");
  EXPECT_EQ(o.duration_s, 12.5);
  EXPECT_EQ(o.count, 7);
  EXPECT_EQ(o.seed, 18446744073709551615ull);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.name, "hall");
  EXPECT_EQ(o.point, Eigen::Vector2d(3, -4));
  ASSERT_EQ(o.polygon.size(), 3u);
  EXPECT_EQ(o.polygon[2], Eigen::Vector2d(1, 1));
  EXPECT_EQ(o.weights, (std::vector<double>{0.1, 0.9, 0.0}));
  EXPECT_EQ(o.inner.radius_m, 0.5);
  ASSERT_EQ(o.items.size(), 2u);
  EXPECT_EQ(o.items[0].radius_m, 1.0);
  EXPECT_EQ(o.items[1].kind, "b");
  EXPECT_EQ(o.items[1].radius_m, 0.3);  // default inside a list item
}

TEST(ArchiveTest, UnknownKeyNamesLineColumnAndSuggestion) {
  // Line 3, column 1: the mistyped key.
  EXPECT_THAT([] { ReadYamlText<Outer>("count: 1\nname: a\ndurration_s: 5\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:3:1:"),
                                              HasSubstr("unknown key 'durration_s'"),
                                              HasSubstr("did you mean 'duration_s'"))));
}

TEST(ArchiveTest, UnknownNestedKeyNamesItsPath) {
  EXPECT_THAT([] { ReadYamlText<Outer>("items:\n  - {radius_m: 1}\n  - {radius: 2}\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:3:6:"), HasSubstr("items.1: unknown key 'radius'"),
                                              HasSubstr("did you mean 'radius_m'"))));
}

TEST(ArchiveTest, OutOfRangeValueNamesValueAndRange) {
  EXPECT_THAT([] { ReadYamlText<Outer>("duration_s: -3\n", "s.yaml"); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("s.yaml:1:13: duration_s: -3 is out of range; expected > 0"))));
  EXPECT_THAT([] { ReadYamlText<Outer>("weights: [0.5, 2]\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:1:16:"), HasSubstr("weights.1"),
                                              HasSubstr("in [0, 1]"))));
}

TEST(ArchiveTest, MistypedValuesAreRejected) {
  EXPECT_THAT([] { ReadYamlText<Outer>("duration_s: long\n"); },
              ThrowsMessage<InputError>(HasSubstr("'long' is not a number")));
  EXPECT_THAT([] { ReadYamlText<Outer>("count: 1.5\n"); },
              ThrowsMessage<InputError>(HasSubstr("'1.5' is not a whole number")));
  EXPECT_THAT([] { ReadYamlText<Outer>("flag: yes\n"); },
              ThrowsMessage<InputError>(HasSubstr("expected true or false")));
  EXPECT_THAT([] { ReadYamlText<Outer>("seed: -1\n"); },
              ThrowsMessage<InputError>(HasSubstr("'-1' is not a whole number")));
  EXPECT_THAT([] { ReadYamlText<Outer>("duration_s: .nan\n"); },
              ThrowsMessage<InputError>(HasSubstr("is not a number")));
  EXPECT_THAT([] { ReadYamlText<Outer>("inner: {kind: c}\n"); },
              ThrowsMessage<InputError>(HasSubstr("inner.kind: 'c' is not a choice; expected one of: a, b")));
  EXPECT_THAT([] { ReadYamlText<Outer>("inner: 3\n"); },
              ThrowsMessage<InputError>(HasSubstr("inner: expected a mapping of keys, got '3'")));
  EXPECT_THAT([] { ReadYamlText<Outer>("point: [1, 2, 3]\n"); },
              ThrowsMessage<InputError>(HasSubstr("expected a list of 2 numbers")));
}

TEST(ArchiveTest, CrossFieldCheckIsLocatedAtItsMapping) {
  EXPECT_THAT([] { ReadYamlText<Outer>("name: a\ncount: 200\n", "s.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("count must stay below 100")));
}

struct Interval {
  double low{0.0};
  double high{1.0};
  void Serialize(Archive& a) {
    a.Visit("low", &low);
    a.Visit("high", &high);
    a.Require(high > low, "high must exceed low", {{"high", high}, {"low", low}});
  }
};

TEST(ArchiveTest, NumericCrossFieldCheckIsLocatedAtItsKeyAndGivesTheValues) {
  EXPECT_NO_THROW(ReadYamlText<Interval>("low: 1\nhigh: 2\n", "r.yaml"));
  EXPECT_THAT([] { ReadYamlText<Interval>("low: 2\nhigh: 1.5\n", "r.yaml"); },
              ThrowsMessage<InputError>(
                  HasSubstr("r.yaml:2:7: high: high must exceed low; got high 1.5, low 2")));
  EXPECT_THAT([] { ReadYamlText<Interval>("low: 2\n", "r.yaml", {"high=-1"}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("--set high=-1"),
                                              HasSubstr("got high -1, low 2"))));
}

struct Placed {
  std::string edge;
  double end_m{0.0};
  KeyPlaces places;
  void Serialize(Archive& a) {
    a.Visit("edge", &edge);
    a.Visit("end_m", &end_m);
    places.Read(a, {"edge", "end_m"});
  }
};
struct Places {
  std::vector<Placed> items;
  void Serialize(Archive& a) { a.Visit("items", &items); }
};

TEST(ArchiveTest, KeyPlacesGiveWhereEachKeyWasRead) {
  const Places p = ReadYamlText<Places>("items:\n  - {edge: w0}\n  - {end_m: 3, edge: e1}\n",
                                        "p.yaml");
  ASSERT_EQ(p.items.size(), 2u);
  EXPECT_EQ(p.items[0].places.Of("edge", "x"), "p.yaml:2:12: items.0.edge");
  // An absent key is placed at its mapping.
  EXPECT_EQ(p.items[0].places.Of("end_m", "x"), "p.yaml:2:5: items.0.end_m");
  EXPECT_EQ(p.items[1].places.Of("end_m", "x"), "p.yaml:3:13: items.1.end_m");
  // A value that was not read has only its key path.
  EXPECT_EQ(Placed{}.places.Of("edge", "items.2.edge"), "items.2.edge");
}

TEST(ArchiveTest, InvalidYamlNamesTheLine) {
  EXPECT_THAT([] { ReadYamlText<Outer>("a: [1, 2\nb: 3\n", "s.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("s.yaml:"), HasSubstr("not valid YAML"))));
}

TEST(ArchiveTest, OverridesApplyBeforeReadingAndAreNamedInErrors) {
  const Outer o = ReadYamlText<Outer>("count: 1\nitems: [{radius_m: 1}]\n", "s.yaml",
                                      {"count=5", "inner.kind=b", "items.0.radius_m=2.5"});
  EXPECT_EQ(o.count, 5);
  EXPECT_EQ(o.inner.kind, "b");
  EXPECT_EQ(o.items[0].radius_m, 2.5);
  EXPECT_THAT([] { ReadYamlText<Outer>("", "s.yaml", {"duration_s=-1"}); },
              ThrowsMessage<InputError>(HasSubstr("--set duration_s=-1: duration_s: -1 is out of range")));
  EXPECT_THAT([] { ReadYamlText<Outer>("", "s.yaml", {"durations=1"}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("--set durations=1"), HasSubstr("did you mean 'duration_s'"))));
  EXPECT_THAT([] { ReadYamlText<Outer>("", "s.yaml", {"count"}); },
              ThrowsMessage<InputError>(HasSubstr("expected KEY.PATH=VALUE")));
  EXPECT_THAT([] { ReadYamlText<Outer>("items: []\n", "s.yaml", {"items.3.radius_m=1"}); },
              ThrowsMessage<InputError>(HasSubstr("is not an index of that list")));
  EXPECT_THAT([] { ReadYamlText<Outer>("count: 1\n", "s.yaml", {"count.x=1"}); },
              ThrowsMessage<InputError>(HasSubstr("addresses into a plain value")));
}

TEST(ArchiveTest, WriteThenReadRoundTripsExactly) {
  Outer o;
  o.duration_s = 0.1;  // shortest round-trip text: "0.1", not 0.10000000000000001
  o.seed = 42;
  o.polygon = {{0, 0}, {2.5, 0}, {2.5, 1.0 / 3.0}};
  o.items = {Inner{.radius_m = 0.7, .kind = "b"}};
  const std::string text = WriteYaml(o);
  EXPECT_THAT(text, HasSubstr("duration_s: 0.1\n"));
  const Outer back = ReadYamlText<Outer>(text);
  EXPECT_EQ(back.duration_s, o.duration_s);
  EXPECT_EQ(back.seed, 42u);
  EXPECT_EQ(back.polygon, o.polygon);
  ASSERT_EQ(back.items.size(), 1u);
  EXPECT_EQ(back.items[0].radius_m, 0.7);
  EXPECT_EQ(back.items[0].kind, "b");
  EXPECT_EQ(WriteYaml(back), text);
}

TEST(ArchiveTest, MissingFileIsAnInputError) {
  EXPECT_THAT([] { ReadYamlFile<Outer>("no/such/scenario.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("no/such/scenario.yaml: no such file")));
}

}  // namespace
}  // namespace footfall
