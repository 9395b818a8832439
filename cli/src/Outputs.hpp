// Where a command writes. Output paths are checked before any work (a folder
// under a regular file, a file where a folder must be, an empty path, an
// unknown picture format are bad input, exit 2); a plan removes the files of
// an earlier run into the same folder before it starts, so that what the
// folder holds afterwards is this run's alone; and a run stopped by SIGINT,
// SIGTERM, SIGHUP or SIGQUIT while it writes leaves no `*.partial` file behind.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace itplan::cli {

// Why `dir` cannot be an output folder (to be created if missing), or nothing.
std::optional<std::string> folder_problem(const std::filesystem::path& dir);

// Why `file` cannot be written as one of `extensions` (".svg", ...), or nothing.
std::optional<std::string> file_problem(const std::filesystem::path& file,
                                        std::initializer_list<std::string_view> extensions);

// Prints "itplan: OPTION: PROBLEM" and returns the bad-input exit status.
int refuse_output(std::string_view option, const std::string& problem);

// Every file `itplan plan` may write into its folder.
const std::vector<std::string>& plan_output_names();

// Removes `names` from `dir` and their regular `.partial` leftovers; says
// why when one cannot be removed (the folder is not the user's to write, say).
std::optional<std::string> remove_outputs(const std::filesystem::path& dir, const std::vector<std::string>& names);

// From now on SIGINT, SIGTERM, SIGHUP and SIGQUIT remove these files' `.partial` twins before
// the process ends as the signal says.
void remove_partials_on_signal(const std::vector<std::filesystem::path>& files);

}  // namespace itplan::cli
