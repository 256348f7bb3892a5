// Parameter tables: set, validate, nest, rules, and the docs made from them.

#include "autoscan/core/params.h"

#include <gtest/gtest.h>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/pose.h"

namespace autoscan::core {
namespace {

struct Inner {
  float radius = 1.0f;
  int count = 3;
};
struct Outer {
  double speed = 0.5;
  bool on = true;
  Inner inner;
  double lo = 1.0, hi = 2.0;
};

const ParamTable<Inner>& InnerTable() {
  static const auto t = ParamTable<Inner>()
                            .Add("radius", &Inner::radius, "m", Range::Positive(), "a radius", "a")
                            .Add("count", &Inner::count, "", Range::AtLeast(1), "a count", "b");
  return t;
}

const ParamTable<Outer>& OuterTable() {
  static const auto t =
      ParamTable<Outer>()
          .Add("speed", &Outer::speed, "m/s", Range::OpenClosed(0, 1), "a speed", "c")
          .Add("on", &Outer::on, "", Range::Closed(0, 1), "a switch", "d")
          .Nest(&Outer::inner, InnerTable(), "inner-")
          .Add("lo", &Outer::lo, "m", Range::Any(), "low", "e")
          .Add("hi", &Outer::hi, "m", Range::Any(), "high", "e")
          .Rule([](const Outer& o) { return o.lo <= o.hi; }, "lo", "<=", "hi");
  return t;
}

std::string ErrorOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTable, ListsEveryFieldWithItsDefaultInOrder) {
  const std::vector<ParamDoc> docs = OuterTable().Docs("x.");
  std::vector<std::string> keys;
  for (const ParamDoc& d : docs) keys.push_back(d.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"x.speed", "x.on", "x.inner-radius", "x.inner-count",
                                            "x.lo", "x.hi"}));
  EXPECT_EQ(docs[0].default_value, 0.5);
  EXPECT_EQ(docs[1].type, ParamType::kSwitch);
  EXPECT_EQ(docs[3].type, ParamType::kInteger);
  EXPECT_EQ(docs[2].unit, "m");
  const Outer changed{0.25, false, {2.5f, 4}, 0, 0};
  const auto values = OuterTable().Values(changed);
  EXPECT_EQ(values[2], (std::pair<std::string, double>{"inner-radius", 2.5}));
  EXPECT_EQ(values[3].second, 4.0);
}

TEST(ParamTable, SetsFieldsThroughNestedTablesAndRefusesBadValuesByKey) {
  Outer o;
  EXPECT_TRUE(OuterTable().Set(o, "inner-count", 7));
  EXPECT_TRUE(OuterTable().Set(o, "speed", 0.75));
  EXPECT_EQ(o.inner.count, 7);
  EXPECT_EQ(o.speed, 0.75);
  EXPECT_FALSE(OuterTable().Set(o, "nope", 1));
  EXPECT_EQ(ErrorOf([&] { OuterTable().Set(o, "speed", 0, "x."); }),
            "x.speed = 0: must be in (0, 1]");
  EXPECT_EQ(ErrorOf([&] { OuterTable().Set(o, "inner-count", 2.5); }),
            "inner-count = 2.5: must be a whole number");
  EXPECT_EQ(ErrorOf([&] { OuterTable().Set(o, "on", 0.5); }), "on = 0.5: must be 0 or 1");
  EXPECT_EQ(ErrorOf([&] { OuterTable().Set(o, "inner-radius", NAN); }),
            "inner-radius = nan: must be > 0");
  // Found by fuzzing (a world's heightfield seed of 1e36): a whole number beyond the field's type
  // was cast to it, which is undefined behaviour; it is refused, nested or not.
  EXPECT_EQ(ErrorOf([&] { OuterTable().Set(o, "inner-count", 1e36); }),
            "inner-count = 1e+36: must be below 2.14748e+09 (the largest this field holds)");
  EXPECT_EQ(o.inner.count, 7);
  EXPECT_TRUE(OuterTable().Set(o, "on", 1));  // a switch holds 1
}

TEST(ParamTable, ValidateChecksRangesAndRules) {
  Outer o;
  EXPECT_EQ(ErrorOf([&] { OuterTable().Validate(o); }), "");
  o.inner.radius = -1.0f;
  EXPECT_EQ(ErrorOf([&] { OuterTable().Validate(o, "x."); }), "x.inner-radius = -1: must be > 0");
  o.inner.radius = 1.0f;
  o.lo = 3.0;
  EXPECT_EQ(ErrorOf([&] { OuterTable().Validate(o, "x."); }), "x.lo = 3: must be <= x.hi (2)");
}

// A nested table can leave keys out (a second tracker taking the first one's regulations but
// not its lookahead); the rules that name a left-out key go with it.
TEST(ParamTable, NestCanLeaveKeysOut) {
  struct Holder {
    Outer outer;
    double gain = 1.0;
  };
  const auto table = ParamTable<Holder>()
                         .Add("gain", &Holder::gain, "", Range::Positive(), "a gain", "f")
                         .Nest(&Holder::outer, OuterTable(), "", {"on", "inner-count", "lo"});
  std::vector<std::string> keys;
  for (const ParamDoc& d : table.Docs("")) keys.push_back(d.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"gain", "speed", "inner-radius", "hi"}));
  Holder h;
  EXPECT_FALSE(table.Set(h, "on", 0));
  h.outer.lo = 5.0;  // lo > hi: the rule went with lo
  EXPECT_EQ(ErrorOf([&] { table.Validate(h); }), "");
}

TEST(ParamTable, HelpAndMarkdownCarryEveryColumn) {
  const std::vector<ParamDoc> docs = OuterTable().Docs("x.");
  const std::string help = HelpLines(docs);
  EXPECT_NE(help.find("x.speed"), std::string::npos);
  EXPECT_NE(help.find("0.5 m/s"), std::string::npos);
  EXPECT_NE(help.find("in (0, 1]"), std::string::npos);
  const std::string md = MarkdownTable(docs);
  EXPECT_NE(md.find("| `x.inner-count` | 3 |  | whole, >= 1 | a count | b |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| `x.on` | 1 |  | 0 or 1 | a switch | d |"), std::string::npos) << md;
}

TEST(ParseAssignment, ReadsKeyAndFiniteValue) {
  EXPECT_EQ(ParseAssignment("a.b=0.5", "--param"), (std::pair<std::string, double>{"a.b", 0.5}));
  EXPECT_NE(ErrorOf([] { ParseAssignment("a.b", "--param"); }).find("expected key=value"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseAssignment("a.b=x", "--param"); }).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseAssignment("a.b=inf", "--param"); }).find("not a finite number"),
            std::string::npos);
}

TEST(Range, DescribesAndAcceptsItsInterval) {
  EXPECT_EQ(Range::Positive().Describe(), "> 0");
  EXPECT_EQ(Range::Closed(0, 1).Describe(), "in [0, 1]");
  EXPECT_EQ(Range::Any().Describe(), "a finite number");
  EXPECT_FALSE(Range::Positive().Accepts(0.0));
  EXPECT_TRUE(Range::NonNegative().Accepts(0.0));
  EXPECT_FALSE(Range::Any().Accepts(INFINITY));
}

TEST(DidYouMean, SuggestsOnlyWhatIsClose) {
  EXPECT_EQ(DidYouMean("tracker.sped", {"tracker.speed", "planner.sigma"}), "tracker.speed");
  EXPECT_EQ(DidYouMean("zzz", {"tracker.speed"}), "");
  EXPECT_EQ(DidYouMeanSuffix("papr", {"paper"}), " (did you mean 'paper'?)");
  EXPECT_EQ(JoinNames({"a", "b"}), "a, b");
}

TEST(WrapAngle, WrapsExactlyIntoMinusPiPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(3 * M_PI / 2), -M_PI / 2);
  EXPECT_DOUBLE_EQ(WrapAngle(-5 * M_PI / 2), -M_PI / 2);
  EXPECT_DOUBLE_EQ(WrapAngle(0.25), 0.25);
  EXPECT_LE(std::abs(WrapAngle(1e6)), M_PI);
}

enum class Shape { kRound = 0, kSquare = 1, kStar = 2 };
struct Choosing {
  Shape shape = Shape::kSquare;
};

const ParamTable<Choosing>& ChoiceTable() {
  static const auto t = ParamTable<Choosing>().AddChoice(
      "shape", &Choosing::shape, {"round", "square", "star"}, "a shape", "f");
  return t;
}

// A choice is its index in the table and its name everywhere a user reads or writes it.
TEST(ParamTable, AChoiceTakesItsNamesAndStoresItsIndex) {
  const std::vector<ParamDoc> docs = ChoiceTable().Docs("x.");
  ASSERT_EQ(docs.size(), 1u);
  EXPECT_EQ(docs[0].type, ParamType::kChoice);
  EXPECT_EQ(docs[0].default_value, 1.0);
  EXPECT_EQ(FormatValue(docs[0], docs[0].default_value), "square");
  EXPECT_EQ(ParseAssignment("x.shape=star", "--param", docs),
            (std::pair<std::string, double>{"x.shape", 2.0}));
  EXPECT_NE(ErrorOf([&] {
              ParseAssignment("x.shape=hexagon", "--param", docs);
            }).find("--param x.shape: 'hexagon' is not one of round, square, star"),
            std::string::npos);
  Choosing c;
  ChoiceTable().Set(c, "shape", 0.0);
  EXPECT_EQ(c.shape, Shape::kRound);
  EXPECT_NE(ErrorOf([&] {
              ChoiceTable().Set(c, "shape", 3.0);
            }).find("must be one of round, square, star"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ChoiceTable().Set(c, "shape", 0.5); }).find("must be one of"),
            std::string::npos);
  EXPECT_NE(MarkdownTable(docs).find("| `x.shape` | square |  | one of round, square, star |"),
            std::string::npos);
  EXPECT_NE(HelpLines(docs).find("square"), std::string::npos);
}

}  // namespace
}  // namespace autoscan::core
