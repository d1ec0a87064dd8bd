#pragma once
// Scene parameters: every key users may set (INTERFACE.md), with its type, range and unit, and
// the per-run set of values. Input is checked here, before anything runs: a bad key or value is
// a BadInput naming the parameter and what it accepts (exit code 2).
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sph::scenarios {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ParamType { Real, Integer, Choice, Flag };

struct ParamSpec {
  std::string_view name;
  ParamType type;
  std::string_view unit;
  std::string_view help;
  double min = 0.0, max = 0.0;
  bool min_open = false;     // the range excludes min
  bool allow_auto = false;   // "auto": the scene derives the value (k from σ, c0 from the flow)
  std::vector<std::string_view> choices = {};
};

const std::vector<ParamSpec>& parameter_registry();
const ParamSpec* find_parameter(std::string_view name);
// The registered key closest to `name` (edit distance), for "did you mean" hints.
std::string closest_parameter(std::string_view name);

// One parameter's value: the text as given (for params.toml and the summary), and the number it
// was parsed into once, when it was checked.
struct ParamValue {
  const ParamSpec* spec;
  std::string text;
  double number = 0.0;  // Real and Integer, unless "auto"
  bool is_auto = false;
};

// The parameters of one run: the keys a scene uses, each with its default, then the user's
// overrides, each checked and parsed when it is given.
class ParamSet {
 public:
  explicit ParamSet(std::string scene = {}) : scene_(std::move(scene)) {}

  // Declares that the scene uses `name`, with a default value (checked like any input).
  void define(std::string_view name, std::string_view default_value);
  // Sets a user value; rejects keys the scene does not use and values out of range.
  void set(std::string_view name, std::string_view value);
  // Records the value a scene derived for an "auto" parameter, for the summary.
  void resolve(std::string_view name, double value);

  bool has(std::string_view name) const { return values_.find(name) != values_.end(); }
  bool is_auto(std::string_view name) const;
  double real(std::string_view name) const;
  long integer(std::string_view name) const;
  std::string choice(std::string_view name) const;
  bool flag(std::string_view name) const;

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }
  const std::string& scene() const { return scene_; }

 private:
  const ParamValue& value(std::string_view name) const;
  void store(const ParamSpec& spec, std::string_view text);
  std::string scene_;
  std::map<std::string, ParamValue, std::less<>> values_;
};

// Parses "KEY=VALUE".
std::pair<std::string, std::string> split_assignment(std::string_view assignment);

}  // namespace sph::scenarios
