// silclip — command-line arguments of one subcommand, checked against what it accepts.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

namespace silclip {

struct OptionSpec {
  std::string name;   // "--faces"
  bool takes_value;   // --faces N, or a flag such as --json
};

struct CliArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::set<std::string> flags;

  bool flag(const std::string& name) const { return flags.count(name) != 0; }
  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::string value(const std::string& name, const std::string& fallback = "") const;
  // Typed getters: a malformed or out-of-range value is an InputError naming the option.
  long long integer(const std::string& name, long long fallback, long long lo, long long hi) const;
  double number(const std::string& name, double fallback, double lo, double hi) const;
};

// "x,y,z" -> three finite doubles; an InputError naming the option otherwise.
void parse_xyz(const std::string& option, const std::string& text, double out[3]);

// --size WxH into *w, *h when given (each side in [min_side, 16384]); an InputError otherwise.
void parse_size_option(const CliArgs& a, int min_side, int* w, int* h);

// `path`, the value of `option`, can be written: not empty, its folder exists and takes a new
// file (tried with a probe file, made and removed), and it is no folder itself. Checked before any
// work, so a bad path fails at once, not after the hull. An InputError (one line, with the
// system's reason) otherwise. "--output" is named "-o" in the messages.
void check_output_path(const std::string& option, const std::string& path);
// The probe alone: `folder` takes a new file; otherwise an InputError "<what>: cannot write in
// <folder> (<reason>)".
void check_folder_takes_files(const std::string& what, const std::string& folder);

// The value of `option` as a file to write: named, ending in one of `extensions` (".png",
// ".glb"; any case; otherwise an InputError "<option> <path>: <wrong_extension>") and passing
// check_output_path, in that order.
std::string output_file_option(const CliArgs& a, const std::string& option, const std::vector<std::string>& extensions,
                               const std::string& wrong_extension);
inline std::string png_output_option(const CliArgs& a, const std::string& option, const std::string& command) {
  return output_file_option(a, option, {".png"}, command + " writes .png");
}

// args excludes the program and command names. Accepts "--opt value" and "--opt=value";
// "-o" is an alias of "--output". Unknown options are an InputError.
CliArgs parse_cli_args(const std::string& command, const std::vector<std::string>& args,
                       const std::vector<OptionSpec>& spec);

// parse_cli_args for a command that reads exactly one `what` (its MODEL): any other count of
// positional arguments is an InputError "<command> needs exactly one <what>; see silclip
// <command> --help", after the options have been checked.
CliArgs parse_model_args(const std::string& command, const std::vector<std::string>& args,
                         const std::vector<OptionSpec>& spec, const std::string& what = "MODEL");

}  // namespace silclip
