// The command-line tools' options (simulate_rig, fuse_bag, evaluate, fusion_demo), read with
// boost::program_options, so that all four behave alike:
//  - `--name VALUE` and `--name=VALUE`; values may start with '-' (`--seed -1` is then refused
//    by its bounds, not taken for an option);
//  - `--help` (or -h) prints every option with its default and its bounds on stdout, exit 0;
//  - a bad command line (an unknown option, a missing or bad value, a number out of its
//    bounds, a stray argument) is ONE line on stderr naming the tool, the option and the value,
//    exit 2 (kUsageError);
//  - a default that is one of the package's files is found through packageFile() when it is
//    needed (shown as such in --help), so that naming the file works without rospack.
#pragma once

#include <boost/program_options.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "skeleton_fusion/ros/package_files.h"

namespace skeleton_fusion::tools {

// The exit status of a bad command line (and of nothing else).
constexpr int kUsageError = 2;

// "1000", "0.05", "1e-06": a bound or default as a user would write it.
inline std::string numberText(double value) {
  if (std::abs(value) < 1e15 && value == std::floor(value)) {
    return std::to_string(static_cast<long long>(value));
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// The values a number may take: low <= x (or low < x) and x <= high, in `unit`.
struct Bounds {
  double low = -std::numeric_limits<double>::max();
  double high = std::numeric_limits<double>::max();
  bool low_open = false;  // x must be above low, not equal to it
  std::string unit;       // "Hz", "s", "m"; empty for none

  static Bounds closed(double low, double high, std::string unit = "") {
    return {low, high, false, std::move(unit)};
  }
  static Bounds aboveZero(double high, std::string unit = "") {
    return {0.0, high, true, std::move(unit)};
  }

  // "0 < HZ <= 1000 Hz" for --help.
  std::string text(const std::string& value_name) const {
    return numberText(low) + (low_open ? " < " : " <= ") + value_name + " <= " +
           numberText(high) + (unit.empty() ? "" : " " + unit);
  }
  // Empty when `value` is within; otherwise which bound it breaks, e.g. "is above the bound
  // 1000 Hz".
  std::string problem(double value) const {
    const std::string suffix = unit.empty() ? "" : " " + unit;
    if (value > high) return "is above the bound " + numberText(high) + suffix;
    if (low_open && !(value > low)) return "must be above " + numberText(low) + suffix;
    if (value < low) return "is below the bound " + numberText(low) + suffix;
    return {};
  }
};

// A number in `text`, the whole text: empty when it is one (then in *value), else what is wrong.
inline std::string numberProblem(const std::string& text, double* value) {
  const char* first = text.c_str();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, *value);
  if (first == last || end != last || error == std::errc::invalid_argument) return "is not a number";
  if (error == std::errc::result_out_of_range || !std::isfinite(*value)) {
    return "is not a finite number";
  }
  return {};
}

// A number within `bounds` in `text`: empty when it is one (then in *value), else what is wrong
// ("is not a number", "is above the bound 1000 Hz", ...).
inline std::string numberWithin(const std::string& text, const Bounds& bounds, double* value) {
  const std::string problem = numberProblem(text, value);
  return problem.empty() ? bounds.problem(*value) : problem;
}

// How --help shows an option's default: a text, or one computed only when --help asks (e.g.
// from a package file).
class Shown {
 public:
  Shown() = default;
  Shown(std::string text) : text_(std::move(text)) {}
  Shown(const char* text) : text_(text) {}
  Shown(std::function<std::string()> compute) : compute_(std::move(compute)) {}
  bool empty() const { return text_.empty() && !compute_; }
  std::string operator()() const { return compute_ ? compute_() : text_; }

 private:
  std::string text_;
  std::function<std::string()> compute_;
};

class CommandLine {
 public:
  // usage: what follows the tool's name, e.g. "--output OUT.bag [options]"; about: what the
  // tool does, for --help.
  CommandLine(std::string tool, std::string usage, std::string about)
      : tool_(std::move(tool)), usage_(std::move(usage)), about_(std::move(about)) {}

  // --NAME VALUE: any text. *target holds the default; `shown` describes it in --help (empty:
  // *target as it is, or "none" when it is empty).
  void text(const std::string& name, std::string* target, const std::string& value_name,
            const std::string& help, Shown shown = {}) {
    if (shown.empty()) shown = target->empty() ? "none" : *target;
    add(name, value_name, help, std::move(shown), storedIn(target));
  }

  // --NAME VALUE, repeatable: each one given is an item of *target (which holds the default,
  // replaced by the items given); `shown` describes the default (empty: the items, or "none").
  void texts(const std::string& name, std::vector<std::string>* target, const std::string& value_name,
             const std::string& help, Shown shown = {}) {
    if (shown.empty()) shown = target->empty() ? "none" : joined(*target, " ");
    add(name, value_name, help + " (repeatable)", std::move(shown),
        [target, first = std::make_shared<bool>(true)](const std::string& value) {
          if (*first) target->clear();  // the items given replace the default
          *first = false;
          target->push_back(value);
          return std::string();
        });
    options_.back().repeatable = true;
  }

  // --NAME VALUE that must be given.
  void required(const std::string& name, std::string* target, const std::string& value_name,
                const std::string& help) {
    required_.push_back(name);
    add(name, value_name, help + " (required)", {}, storedIn(target));
  }

  // --NAME FILE whose default is the package's file `relative` (e.g. "config/fusion.yaml"),
  // found with packageFile() only when it is not given (parse() fails with exit 1 when it
  // cannot be found) or for --help. describe(path), if given, adds to --help what the default
  // file says (e.g. its method).
  void packageFile(const std::string& name, std::string* target, const std::string& relative,
                   const std::string& help,
                   std::function<std::string(const std::string&)> describe = nullptr) {
    package_defaults_.push_back({name, target, relative});
    add(name, "FILE", help,
        std::function<std::string()>([relative, describe] {
          std::string shown = "the package's " + relative + ", ";
          try {
            const std::string path = skeleton_fusion::packageFile(relative);
            shown += path;
            if (describe) {
              try {
                shown += " (" + describe(path) + ")";
              } catch (const std::exception& error) {
                shown += std::string(" (unreadable: ") + error.what() + ")";
              }
            }
          } catch (const std::exception& error) {
            shown += std::string("not found here: ") + error.what();
          }
          return shown;
        }),
        storedIn(target));
  }

  // --NAME X: a number within `bounds`. *target holds the default; `shown` describes it
  // (empty: the number).
  void number(const std::string& name, double* target, const std::string& value_name,
              const Bounds& bounds, const std::string& help, Shown shown = {}) {
    if (shown.empty()) shown = numberText(*target);
    add(name, value_name, help + " (" + bounds.text(value_name) + ")", std::move(shown),
        [target, bounds](const std::string& value) {
          double number = 0.0;
          const std::string problem = numberWithin(value, bounds, &number);
          if (problem.empty()) *target = number;
          return problem;
        });
  }

  // --NAME N: a whole number within `bounds` (by default those of unsigned).
  void whole(const std::string& name, unsigned* target, const std::string& value_name,
             const std::string& help,
             const Bounds& bounds = Bounds::closed(0, std::numeric_limits<unsigned>::max()),
             Shown shown = {}) {
    if (shown.empty()) shown = std::to_string(*target);
    add(name, value_name, help + " (" + bounds.text(value_name) + ")", std::move(shown),
        [target, bounds](const std::string& value) {
          double number = 0.0;
          std::string problem = numberWithin(value, bounds, &number);
          if (problem.empty() && number != std::floor(number)) problem = "is not a whole number";
          if (problem.empty()) *target = static_cast<unsigned>(number);
          return problem;
        });
  }

  // --NAME WORD: one of `choices`; *target holds the default; `shown` describes it (empty:
  // *target).
  void choice(const std::string& name, std::string* target, const std::string& value_name,
              const std::vector<std::string>& choices, const std::string& help, Shown shown = {}) {
    const std::string names = joined(choices, "|");
    if (shown.empty()) shown = *target;
    add(name, value_name, help + " (" + names + ")", std::move(shown),
        [target, choices, names](const std::string& value) {
          if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
            return "is not one of " + names;
          }
          *target = value;
          return std::string();
        });
  }

  // --NAME A,B,C: a comma-separated list (empty items dropped), each item one of `choices`
  // when they are given; `shown` describes the default.
  void list(const std::string& name, std::vector<std::string>* target,
            const std::string& value_name, const std::string& help, Shown shown,
            const std::vector<std::string>& choices = {}) {
    const std::string listed = choices.empty() ? "" : " (" + joined(choices, ", ") + ")";
    add(name, value_name, help + listed, std::move(shown), [target, choices](const std::string& value) {
      std::vector<std::string> items;
      std::stringstream stream(value);
      std::string item;
      while (std::getline(stream, item, ',')) {
        if (item.empty()) continue;
        if (!choices.empty() && std::find(choices.begin(), choices.end(), item) == choices.end()) {
          return "names " + item + ", which is not one of " + joined(choices, ", ");
        }
        items.push_back(item);
      }
      if (items.empty()) return std::string("names nothing");
      *target = items;
      return std::string();
    });
  }

  // --NAME without a value: *target = when_given. --help shows the default, !when_given.
  void flag(const std::string& name, bool* target, const std::string& help, bool when_given = true) {
    flags_.push_back({name, target, when_given});
    add(name, "", help, {}, nullptr);
  }

  // Reads the command line into the targets. Empty: go on. Otherwise the tool's exit status:
  // 0 after --help (printed on stdout), kUsageError after a bad command line, 1 when a
  // package file that is needed cannot be found (each with one line on stderr).
  std::optional<int> parse(int argc, char** argv) {
    namespace po = boost::program_options;
    po::variables_map values;
    try {
      po::options_description known;
      known.add_options()("help", "");
      for (const Option& option : options_) {
        if (option.repeatable) {
          known.add_options()(option.name.c_str(), po::value<std::vector<std::string>>(), "");
        } else if (option.assign) {
          known.add_options()(option.name.c_str(), po::value<std::string>(), "");
        } else {
          known.add_options()(option.name.c_str(), "");
        }
      }
      known.add_options()(kStray, po::value<std::vector<std::string>>(), "");
      po::positional_options_description stray;
      stray.add(kStray, -1);
      // Long options only, so that a value may start with '-'; -h is --help.
      const auto help_shorthand = [](const std::string& token) {
        return token == "-h" ? std::make_pair(std::string("help"), std::string())
                             : std::make_pair(std::string(), std::string());
      };
      namespace style = po::command_line_style;
      po::store(po::command_line_parser(argc, argv)
                    .options(known)
                    .positional(stray)
                    .style(style::allow_long | style::long_allow_adjacent | style::long_allow_next)
                    .extra_parser(help_shorthand)
                    .run(),
                values);
    } catch (const po::unknown_option& error) {
      return fail("unknown option " + error.get_option_name() + " (" + tool_ +
                  " --help lists the options)");
    } catch (const po::error& error) {
      return fail(error.what());
    }
    if (values.count("help")) {
      printHelp();
      return 0;
    }
    if (values.count(kStray)) {
      return fail("unexpected argument '" + values[kStray].as<std::vector<std::string>>().front() +
                  "' (options are --name VALUE or --name=VALUE; " + tool_ + " --help lists them)");
    }
    for (const Option& option : options_) {
      if (!option.assign || !values.count(option.name)) continue;
      const std::vector<std::string> items =
          option.repeatable ? values[option.name].as<std::vector<std::string>>()
                            : std::vector<std::string>{values[option.name].as<std::string>()};
      for (const std::string& value : items) {
        const std::string problem = value.empty() ? "is empty" : option.assign(value);
        given_.push_back(option.name);
        if (!problem.empty()) {
          return fail("--" + option.name + " " + (value.empty() ? "''" : value) + " " + problem);
        }
      }
    }
    for (const Flag& flag : flags_) {
      if (!values.count(flag.name)) continue;
      given_.push_back(flag.name);
      *flag.target = flag.when_given;
    }
    for (const std::string& name : required_) {
      if (!given(name)) return fail("--" + name + " is required (" + tool_ + " --help)");
    }
    for (const PackageDefault& file : package_defaults_) {
      if (given(file.name)) continue;
      try {
        *file.target = skeleton_fusion::packageFile(file.relative);
      } catch (const std::exception& error) {
        std::cerr << tool_ << ": --" << file.name << ": " << error.what() << "\n";
        return 1;
      }
    }
    return std::nullopt;
  }

  const std::string& tool() const { return tool_; }

  // How many times --NAME was on the command line (after parse()).
  int timesGiven(const std::string& name) const {
    return static_cast<int>(std::count(given_.begin(), given_.end(), name));
  }

  // Whether --NAME was on the command line (after parse()).
  bool given(const std::string& name) const {
    for (const std::string& option : given_) {
      if (option == name) return true;
    }
    return false;
  }

  // "<tool>: <message>" on stderr; returns kUsageError, for checks of the tool's own.
  int fail(const std::string& message) const {
    std::cerr << tool_ << ": " << message << "\n";
    return kUsageError;
  }

  // `text` of --NAME as a number within `bounds` (for a value that may also be a word, such as
  // "--latency auto"): true, or false after fail().
  bool toNumber(const std::string& name, const std::string& text, const Bounds& bounds,
                double* value) const {
    const std::string problem = numberWithin(text, bounds, value);
    if (!problem.empty()) fail("--" + name + " " + text + " " + problem);
    return problem.empty();
  }

 private:
  static constexpr const char* kStray = "stray-arguments";

  struct Option {
    std::string name, value_name, help;
    Shown shown;                                            // the default, for --help
    std::function<std::string(const std::string&)> assign;  // the value's reader; empty: a flag
    bool repeatable = false;                                // may be given several times
  };
  struct Flag {
    std::string name;
    bool* target;
    bool when_given;
  };
  struct PackageDefault {
    std::string name;
    std::string* target;
    std::string relative;
  };

  void add(const std::string& name, const std::string& value_name, const std::string& help,
           Shown shown, std::function<std::string(const std::string&)> assign) {
    options_.push_back({name, value_name, help, std::move(shown), std::move(assign)});
  }

  // The reader of a text value: stores it as it is.
  static std::function<std::string(const std::string&)> storedIn(std::string* target) {
    return [target](const std::string& value) {
      *target = value;
      return std::string();
    };
  }

  static std::string joined(const std::vector<std::string>& items, const std::string& separator) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
    return text;
  }

  void printHelp() const {
    namespace po = boost::program_options;
    po::options_description described("options (--name VALUE or --name=VALUE)", 110, 60);
    for (const Option& option : options_) {
      const std::string shown = option.shown.empty() ? std::string() : option.shown();
      const std::string help = option.help + (shown.empty() ? "" : "; default: " + shown);
      if (option.assign) {
        described.add_options()(option.name.c_str(),
                                po::value<std::string>()->value_name(option.value_name),
                                help.c_str());
      } else {
        described.add_options()(option.name.c_str(), help.c_str());
      }
    }
    described.add_options()("help", "this text (also -h)");
    std::cout << "usage: " << tool_ << " " << usage_ << "\n" << about_ << "\n\n" << described;
  }

  std::string tool_, usage_, about_;
  std::vector<Option> options_;
  std::vector<Flag> flags_;
  std::vector<std::string> required_;
  std::vector<PackageDefault> package_defaults_;
  std::vector<std::string> given_;
};

}  // namespace skeleton_fusion::tools
