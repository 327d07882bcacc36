// shadelab --completion-listing: the parser's own commands, options and
// choices, for the bash completion (docs/install.md).
#include "editor/cli/install_options.h"

#include "core/library/preset_library.h"

#include <ostream>

namespace shadelab::cli {

namespace {

// "a b c" from an option's type name such as "TEXT:{a,b,c}", empty without a set.
std::string choices(const CLI::Option& option) {
    const std::string type = option.get_type_name();
    const std::size_t open = type.find('{'), close = type.find('}', open);
    if (open == std::string::npos || close == std::string::npos) return "";
    std::string list = type.substr(open + 1, close - open - 1);
    for (char& c : list)
        if (c == ',') c = ' ';
    return list;
}

// `text` on one line: records end at a newline and fields at a tab.
std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\t') c = ' ';
    return text;
}

void list_command(std::ostream& out, const CLI::App& command, const std::string& path) {
    out << "command\t" << path << "\t" << one_line(command.get_description()) << "\n";
    for (const CLI::Option* option : command.get_options()) {
        if (option->get_group().empty()) continue;  // hidden
        if (option->get_positional()) {
            out << "positional\t" << path << "\t" << option->get_name() << "\n";
            continue;
        }
        std::string names;
        for (const std::string& s : option->get_snames()) names += (names.empty() ? "-" : " -") + s;
        for (const std::string& l : option->get_lnames()) names += (names.empty() ? "--" : " --") + l;
        out << "option\t" << path << "\t" << names << "\t" << (option->get_expected_min() > 0 ? 1 : 0) << "\t"
            << choices(*option) << "\n";
    }
    for (const CLI::App* sub : const_cast<CLI::App&>(command).get_subcommands([](CLI::App*) { return true; })) {
        if (sub->get_group().empty()) continue;
        list_command(out, *sub, path.empty() ? sub->get_name() : path + " " + sub->get_name());
    }
}

}  // namespace

void print_completion_listing(std::ostream& out, const CLI::App& app) { list_command(out, app, ""); }

void print_preset_names(std::ostream& out) {
    try {
        for (const LibraryEntry& e : PresetLibrary::from_environment().list()) out << e.name << "\n";
    } catch (const LibraryError&) {
        // No library to name: nothing to complete.
    }
}

}  // namespace shadelab::cli
