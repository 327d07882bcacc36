#include "editor/cli/parse_errors.h"

#include "editor/cli/commands.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace shadelab::cli {

namespace {

const CLI::App* child(const CLI::App& app, const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        if (sub->get_name() == name) return sub;
    return nullptr;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
    return names;
}

// Every flag `app` accepts, as typed: "--size", "-o", and the help flag.
std::vector<std::string> option_flags(const CLI::App& app) {
    std::vector<std::string> flags;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames()) flags.push_back("--" + name);
        for (const std::string& name : option->get_snames()) flags.push_back("-" + name);
    }
    return flags;
}

// The deepest subcommand `args` choose, and the words left at its level.
struct Walk {
    const CLI::App* app = nullptr;
    std::string path = "shadelab";    // every subcommand chosen: "shadelab preset show"
    std::string prefix = "shadelab";  // the first only: "shadelab preset"
    std::vector<std::string> words;  // tokens that are neither options nor subcommand names
    std::size_t start = 0;           // the first argument after the last subcommand's name
};

Walk walk(const CLI::App& app, const std::vector<std::string>& args) {
    Walk w;
    w.app = &app;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "--") break;
        if (!arg.empty() && arg[0] == '-') continue;
        if (const CLI::App* sub = child(*w.app, arg)) {
            w.app = sub;
            if (w.path == "shadelab") w.prefix += " " + arg;
            w.path += " " + arg;
            w.words.clear();
            w.start = i + 1;
        } else {
            w.words.push_back(arg);
        }
    }
    return w;
}

std::string list(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // d[i][j]: the edits from a[0, i) to b[0, j).
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[a.size()][b.size()];
}

std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
    for (const std::string& candidate : candidates) {
        const std::size_t distance = edit_distance(word, candidate);
        if (distance < best_distance) {
            best = candidate;
            best_distance = distance;
        }
    }
    return best;
}

std::string command_path(const CLI::App& app, const std::vector<std::string>& args) { return walk(app, args).prefix; }

std::string unknown_subcommand(const CLI::App& app, const std::vector<std::string>& args) {
    const Walk w = walk(app, args);
    const std::vector<std::string> names = subcommand_names(*w.app);
    if (names.empty() || w.words.empty()) return "";
    // A command made of subcommands takes no other word; one that also takes a
    // FILE (the editor's) takes a word for a mistyped subcommand only when it is
    // no file and near a subcommand's name.
    const bool takes_words = !w.app->get_options([](const CLI::Option* o) { return o->get_positional(); }).empty();
    std::error_code ec;
    if (takes_words && (std::filesystem::exists(w.words.front(), ec) || nearest(w.words.front(), names).empty())) return "";
    return w.words.front();
}

std::string parse_error_message(const CLI::App& app, const CLI::ParseError& e, const std::vector<std::string>& args) {
    const Walk w = walk(app, args);
    const std::string help = " (" + w.path + " --help lists them)";
    if (const std::string word = unknown_subcommand(app, args); !word.empty()) {
        const std::vector<std::string> names = subcommand_names(*w.app);
        const std::string guess = nearest(word, names);
        return "'" + word + "' is not a" + (w.app == &app ? "" : " " + w.app->get_name()) + " subcommand; " +
               (guess.empty() ? "the subcommands are " + list(names) : "did you mean '" + guess + "'?");
    }
    // An unknown option is named first, whatever else CLI11 found missing.
    for (std::size_t i = w.start; i < args.size() && args[i] != "--"; ++i) {
        const std::string& arg = args[i];
        {
            if (arg.size() < 2 || arg[0] != '-') continue;
            const std::string flag = arg.substr(0, arg.find('='));
            const std::vector<std::string> flags = option_flags(*w.app);
            if (std::find(flags.begin(), flags.end(), flag) != flags.end()) continue;
            // "-qv" is two short flags, not an unknown option.
            if (flag[1] != '-' && std::all_of(flag.begin() + 1, flag.end(), [&](char c) {
                    return std::find(flags.begin(), flags.end(), std::string("-") + c) != flags.end();
                }))
                continue;
            const std::string guess = nearest(flag, flags);
            return "unknown option " + flag + (guess.empty() ? help : "; did you mean " + guess + "?");
        }
    }
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
        std::string what = e.what();
        const std::size_t colon = what.find(": ");
        return "unexpected argument" + (colon == std::string::npos ? what : what.substr(colon + 1)) +
               " (" + w.path + " --help shows the usage)";
    }
    if (e.get_name() == "RequiredError" && std::string(e.what()) == "A subcommand is required")
        return "a subcommand is required: " + list(subcommand_names(*w.app));
    return std::string(e.what()) + " (" + w.path + " --help shows the usage)";
}

int report_parse_error(CLI::App& app, const CLI::ParseError& e, const std::vector<std::string>& args) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
        app.exit(e);  // --help, --help-all or --version, on standard output
        return kExitOk;
    }
    std::cerr << command_path(app, args) << ": " << parse_error_message(app, e, args) << "\n";
    return kExitBadInput;
}

}  // namespace shadelab::cli
