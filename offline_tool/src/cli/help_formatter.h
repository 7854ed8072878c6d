// help_formatter.h: seamless-bake --help without CLI11's type and validator labels. Each option shows a
// value name a reader can use (a set's choices joined by '|', else NUMBER, N or TEXT), and its default
// and exclusions at the end of its description, where the description does not already state them.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace seamless::cli {

class HelpFormatter : public CLI::Formatter {
public:
    std::string make_option_opts(const CLI::Option* option) const override;
    std::string make_option_desc(const CLI::Option* option) const override;
};

}  // namespace seamless::cli
