// SPDX-License-Identifier: GPL-2.0-or-later
// cli/console_doctest.hpp: the console transcripts of a Markdown page, `$ mathc-verify ...` and the output shown
// under it, run and compared, or rewritten with what the commands print now (`doctest --update`).
//
// A transcript is a ```console block, or a block indented by four spaces whose first line is `$ mathc-verify`.
// In it, a line `$ COMMAND` is run by bash in the page's folder, with `mathc-verify` meaning the running
// program; the lines after it, up to the next `$ ` line or the block's end, are what it must print on standard
// output and standard error together, exactly. A run's progress stream and colour are off, as in a log.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mathc::cli {

/// One `$ COMMAND` of a page and the output shown under it: lines [first_output, end_output) of the page,
/// 0-based, in a block indented by `indent` spaces.
struct console_example {
  std::size_t line = 0;  ///< of the `$ ` line, 0-based
  std::string command;
  std::size_t first_output = 0, end_output = 0;
  std::size_t indent = 0;
  std::string expected;  ///< the output lines, unindented, each ending in a newline
};

/// Every console example of `markdown`, in order.
std::vector<console_example> console_examples(const std::string& markdown);

/// What `command` prints (standard output and standard error together), run by bash in `folder` with
/// `mathc-verify` meaning `program`, within `seconds` (then stopped, and a line saying so is the output).
std::string run_console_command(const std::string& command, const std::string& program, const std::string& folder,
                                double seconds);

/// `markdown` with each example's output lines replaced by `outputs[k]`, indented as its block is.
std::string with_outputs(const std::string& markdown, const std::vector<console_example>& examples,
                         const std::vector<std::string>& outputs);

}  // namespace mathc::cli
