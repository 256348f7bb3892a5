#pragma once
/// Parameters declared once. Each params struct keeps its fields with their defaults and one
/// table lists every field once: its key, unit, valid range, meaning and source (the paper's
/// equation or section, a datasheet, or "ours: measured, see ..."). Validation, the `--param`
/// keys, the `--help` text, metrics.json's "params" block and the parameter tables in docs/ are
/// all made from that table, so the descriptions cannot drift apart.

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "autoscan/core/errors.h"

namespace autoscan::core {

/// The values a parameter may take: an interval, each end open or closed.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, Range{}.max, false, true}; }
  static Range NonNegative() { return {0.0, Range{}.max, true, true}; }
  static Range AtLeast(double lo) { return {lo, Range{}.max, true, true}; }
  static Range Above(double lo) { return {lo, Range{}.max, false, true}; }
  static Range Closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range OpenClosed(double lo, double hi) { return {lo, hi, false, true}; }
  static Range Open(double lo, double hi) { return {lo, hi, false, false}; }

  /// Finite and inside the interval.
  bool Accepts(double v) const;
  /// What "must be" reads: "> 0", ">= 0", "in [0, 1]", "in (0, 1]", "a finite number".
  std::string Describe() const;
};

/// The kind of number a field holds. A choice is an enum stored as its index; --param and the
/// flags take its name.
enum class ParamType { kReal, kInteger, kSwitch, kChoice };

/// What a table says of one parameter, with the struct's default.
struct ParamDoc {
  std::string key;   // "sigma", or with its table's prefix "planner.sigma"
  std::string unit;  // "m", "s", "rad/s", "" for a pure number
  Range range;       // valid values
  ParamType type = ParamType::kReal;
  std::string meaning;  // one line
  std::string source;   // where the default comes from
  double default_value = 0.0;
  std::vector<std::string> choices;  // a choice's names, by index
};

/// The doc of `key` in `docs`, null when there is none.
const ParamDoc* FindDoc(const std::vector<ParamDoc>& docs, const std::string& key);

/// "key=value" with a finite number, or with a choice's name where `docs` has the key as a
/// choice; throws InputError naming `where` otherwise.
std::pair<std::string, double> ParseAssignment(const std::string& text, const std::string& where,
                                               const std::vector<ParamDoc>& docs = {});

/// `text` as a value of `doc`: a choice's name, else a finite number. Throws InputError naming
/// `where` and, for a choice, the names it takes.
double ParseValue(const ParamDoc& doc, const std::string& text, const std::string& where);

/// A value as the docs print it: a choice's name, else FormatNumber.
std::string FormatValue(const ParamDoc& doc, double v);

/// `token` as a finite number; throws InputError "where: 'token' is not a finite number".
double ParseFiniteNumber(const std::string& token, const std::string& where);

/// A number as the docs and --help print it (the shortest form that reads back the same float).
std::string FormatNumber(double v);
/// The shortest text that reads back as the same double (0.6, not 0.59999999999999998).
std::string FormatExact(double v);

/// The table of one params struct P. Fields are numbers (double, float, int, bool, unsigned);
/// a nested struct's table is added under a key prefix.
template <class P>
class ParamTable {
 public:
  /// Adds one field.
  template <class T>
  ParamTable& Add(std::string key, T P::*member, std::string unit, Range range, std::string meaning,
                  std::string source) {
    Entry e;
    e.doc = {std::move(key),     std::move(unit),   range, TypeOf<T>(),
             std::move(meaning), std::move(source), 0.0,   {}};
    e.get = [member](const P& p) { return static_cast<double>(p.*member); };
    e.set = [member](P& p, double v) { p.*member = static_cast<T>(v); };
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {  // to cast safely
      e.largest = static_cast<double>(std::numeric_limits<T>::max());
      e.smallest = static_cast<double>(std::numeric_limits<T>::lowest());
    }
    e.doc.default_value = e.get(P{});
    entries_.push_back(std::move(e));
    return *this;
  }

  /// Adds one enum field whose values are 0 .. names.size() - 1, named `names` in that order.
  template <class E>
  ParamTable& AddChoice(std::string key, E P::*member, std::vector<std::string> names,
                        std::string meaning, std::string source) {
    Entry e;
    e.doc = {std::move(key),
             "",
             Range::Closed(0, static_cast<double>(names.size()) - 1),
             ParamType::kChoice,
             std::move(meaning),
             std::move(source),
             0.0,
             std::move(names)};
    e.get = [member](const P& p) { return static_cast<double>(static_cast<int>(p.*member)); };
    e.set = [member](P& p, double v) { p.*member = static_cast<E>(static_cast<int>(v)); };
    e.doc.default_value = e.get(P{});
    entries_.push_back(std::move(e));
    return *this;
  }

  /// Adds every field of a nested struct (and its rules) with `prefix` before its keys, but those
  /// whose keys are in `skip` (and the rules that name them).
  template <class Q>
  ParamTable& Nest(Q P::*member, const ParamTable<Q>& table, const std::string& prefix,
                   const std::vector<std::string>& skip = {}) {
    const auto skipped = [&](const std::string& key) {
      return std::find(skip.begin(), skip.end(), key) != skip.end();
    };
    for (const auto& sub : table.entries()) {
      if (skipped(sub.doc.key)) continue;
      Entry e;
      e.doc = sub.doc;
      e.doc.key = prefix + sub.doc.key;
      e.get = [member, get = sub.get](const P& p) { return get(p.*member); };
      e.set = [member, set = sub.set](P& p, double v) { set(p.*member, v); };
      e.smallest = sub.smallest;
      e.largest = sub.largest;
      entries_.push_back(std::move(e));
    }
    for (const auto& rule : table.rules()) {
      if (skipped(rule.lhs) || skipped(rule.rhs)) continue;
      rules_.push_back({[member, holds = rule.holds](const P& p) { return holds(p.*member); },
                        prefix + rule.lhs, rule.relation, prefix + rule.rhs});
    }
    return *this;
  }

  /// A rule between two fields, e.g. Rule(holds, "min-lookahead", "<=", "max-lookahead").
  ParamTable& Rule(std::function<bool(const P&)> holds, std::string lhs, std::string relation,
                   std::string rhs) {
    rules_.push_back({std::move(holds), std::move(lhs), std::move(relation), std::move(rhs)});
    return *this;
  }

  /// Every field's doc, in table order, keys with `prefix` before them.
  std::vector<ParamDoc> Docs(const std::string& prefix = "") const {
    std::vector<ParamDoc> docs;
    for (const Entry& e : entries_) {
      docs.push_back(e.doc);
      docs.back().key = prefix + e.doc.key;
    }
    return docs;
  }
  std::vector<std::string> Keys(const std::string& prefix = "") const {
    std::vector<std::string> keys;
    for (const Entry& e : entries_) keys.push_back(prefix + e.doc.key);
    return keys;
  }
  /// (key with prefix, value) of every field of `p`, in table order.
  std::vector<std::pair<std::string, double>> Values(const P& p,
                                                     const std::string& prefix = "") const {
    std::vector<std::pair<std::string, double>> out;
    for (const Entry& e : entries_) out.emplace_back(prefix + e.doc.key, e.get(p));
    return out;
  }
  bool Has(const std::string& key) const { return Find(key) != nullptr; }

  /// Sets the field `key` (without prefix). Throws InputError, naming `prefix + key`, for a
  /// value outside its range or of the wrong kind; false when the table has no such key.
  bool Set(P& p, const std::string& key, double value, const std::string& prefix = "") const {
    const Entry* e = Find(key);
    if (e == nullptr) return false;
    CheckValue(e->doc, prefix + key, value);
    if (!(value >= e->smallest && value < e->largest)) {  // a cast beyond the type is undefined
      throw InputError(prefix + key + " = " + FormatNumber(value) + ": must be below " +
                       FormatNumber(e->largest) + " (the largest this field holds)");
    }
    e->set(p, value);
    return true;
  }

  /// Every field in range and every rule holding; throws InputError naming the key (with
  /// `prefix`), the value and the rule.
  void Validate(const P& p, const std::string& prefix = "") const {
    for (const Entry& e : entries_) CheckValue(e.doc, prefix + e.doc.key, e.get(p));
    for (const RuleEntry& r : rules_) {
      if (r.holds(p)) continue;
      throw InputError(prefix + r.lhs + " = " + FormatNumber(Find(r.lhs)->get(p)) + ": must be " +
                       r.relation + " " + prefix + r.rhs + " (" +
                       FormatNumber(Find(r.rhs)->get(p)) + ")");
    }
  }

  struct Entry {
    ParamDoc doc;
    std::function<double(const P&)> get;
    std::function<void(P&, double)> set;
    // An integer field's type's limits (a double at `largest` already overflows it).
    double smallest = -std::numeric_limits<double>::infinity();
    double largest = std::numeric_limits<double>::infinity();
  };
  struct RuleEntry {
    std::function<bool(const P&)> holds;
    std::string lhs, relation, rhs;  // keys of this table
  };
  const std::vector<Entry>& entries() const { return entries_; }
  const std::vector<RuleEntry>& rules() const { return rules_; }

 private:
  template <class T>
  static constexpr ParamType TypeOf() {
    if constexpr (std::is_same_v<T, bool>) return ParamType::kSwitch;
    if constexpr (std::is_integral_v<T>) return ParamType::kInteger;
    return ParamType::kReal;
  }
  const Entry* Find(const std::string& key) const {
    for (const Entry& e : entries_) {
      if (e.doc.key == key) return &e;
    }
    return nullptr;
  }

  std::vector<Entry> entries_;
  std::vector<RuleEntry> rules_;
};

/// Throws InputError "key = value: must be RULE" unless `value` suits `doc`.
void CheckValue(const ParamDoc& doc, const std::string& key, double value);

/// One --help line per parameter: key, default with unit, range and meaning.
std::string HelpLines(const std::vector<ParamDoc>& docs);

/// A Markdown table of the parameters: key, default, unit, range, meaning, source.
std::string MarkdownTable(const std::vector<ParamDoc>& docs);

}  // namespace autoscan::core
