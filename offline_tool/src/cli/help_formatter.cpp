// help_formatter.cpp: see help_formatter.h.
#include "cli/help_formatter.h"

namespace seamless::cli {

namespace {

// CLI11's type name is "TYPE", "TYPE:VALIDATOR" or "TYPE:{a,b,c}" (validators' descriptions appended).
std::string value_name(const std::string& type_name) {
    const size_t set = type_name.find(":{");
    if (set != std::string::npos) {
        const size_t end = type_name.find('}', set);
        std::string choices = type_name.substr(set + 2, end == std::string::npos ? std::string::npos : end - set - 2);
        for (char& c : choices)
            if (c == ',') c = '|';
        return choices;
    }
    const std::string type = type_name.substr(0, type_name.find_first_of(": "));
    if (type == "FLOAT") return "NUMBER";
    if (type == "INT" || type == "UINT") return "N";
    return type;
}

}  // namespace

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
    if (option->get_type_size() == 0) return "";
    std::string out = " " + value_name(option->get_type_name());
    if (option->get_expected_max() == CLI::detail::expected_max_vector_size) out += " ...";
    return out;
}

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
    std::string out = option->get_description();
    const std::string fallback = option->get_default_str();
    const bool stated = out.find("default") != std::string::npos || (fallback == "0" && out.find("(0: ") != std::string::npos);
    if (option->get_type_size() != 0 && !fallback.empty() && fallback != "[]" && !stated)
        out += " (default " + fallback + ")";
    if (option->get_required() && !option->get_positional()) out += " (required)";
    if (!option->get_excludes().empty()) {
        out += " Not with";
        for (const CLI::Option* other : option->get_excludes()) out += " " + other->get_name();
        out += ".";
    }
    return out;
}

}  // namespace seamless::cli
