#include "book.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace mc::book {

namespace {

// --- text helpers -------------------------------------------------------------

// Every problem is one line; only a drift (see below) has detail lines.
void add(std::vector<Problem>& problems, int line, std::string message) {
    problems.push_back({line, std::move(message), ""});
}

struct Line {
    std::string_view text;  // without its '\n'
    std::size_t begin = 0;  // offset of the first character
    std::size_t end = 0;    // offset just past the '\n' (or the end of the text)
};

std::vector<Line> split_lines(std::string_view text) {
    std::vector<Line> lines;
    std::size_t begin = 0;
    while (begin < text.size()) {
        const std::size_t newline = text.find('\n', begin);
        const std::size_t stop = newline == std::string_view::npos ? text.size() : newline;
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline + 1;
        lines.push_back({text.substr(begin, stop - begin), begin, end});
        begin = end;
    }
    return lines;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

bool is_blank(std::string_view text) { return std::all_of(text.begin(), text.end(), is_space); }

std::string_view trim(std::string_view text) {
    while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
    return text;
}

std::string without_whitespace(std::string_view text) {
    std::string kept;
    for (const char c : text)
        if (!is_space(c)) kept += c;
    return kept;
}

// Names are what a reader can type without quoting: "sample-disk-polar".
bool is_anchor_name(std::string_view name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    });
}

// --- anchor markers -----------------------------------------------------------

struct Marker {
    bool end = false;  // ANCHOR_END rather than ANCHOR
    std::string_view name;
};

// `// ANCHOR: name` or `// ANCHOR_END: name` (or with `#`, for CMake files).
std::optional<Marker> parse_marker(std::string_view line) {
    std::string_view rest = trim(line);
    if (rest.starts_with("//"))
        rest.remove_prefix(2);
    else if (rest.starts_with("#"))
        rest.remove_prefix(1);
    else
        return std::nullopt;
    rest = trim(rest);
    for (const bool end : {false, true}) {
        const std::string_view keyword = end ? "ANCHOR_END:" : "ANCHOR:";
        if (rest.starts_with(keyword)) return Marker{end, trim(rest.substr(keyword.size()))};
    }
    return std::nullopt;
}

struct OpenAnchor {
    int line = 0;
    std::string text;
};

// --- fences -------------------------------------------------------------------

struct Fence {
    char mark = '`';
    std::size_t length = 0;
};

// Up to three spaces, then ``` or ~~~ (or longer), as in CommonMark.
std::size_t fence_indent(std::string_view line) {
    std::size_t indent = 0;
    while (indent < line.size() && indent < 3 && line[indent] == ' ') ++indent;
    return indent;
}

std::optional<Fence> opening_fence(std::string_view line) {
    line.remove_prefix(fence_indent(line));
    if (line.empty() || (line.front() != '`' && line.front() != '~')) return std::nullopt;
    const char mark = line.front();
    const std::size_t length = std::min(line.find_first_not_of(mark), line.size());
    if (length < 3) return std::nullopt;
    if (mark == '`' && line.find('`', length) != std::string_view::npos) return std::nullopt;  // inline code
    return Fence{mark, length};
}

bool closes(const Fence& fence, std::string_view line) {
    line.remove_prefix(fence_indent(line));
    const std::size_t length = std::min(line.find_first_not_of(fence.mark), line.size());
    return length >= fence.length && is_blank(line.substr(length));
}

// The index of the line closing the fence opened at `open`, if any.
std::optional<std::size_t> closing_line(const std::vector<Line>& lines, std::size_t open,
                                        const Fence& fence) {
    for (std::size_t i = open + 1; i < lines.size(); ++i)
        if (closes(fence, lines[i].text)) return i;
    return std::nullopt;
}

// --- book.md lines ------------------------------------------------------------

// The value of `<!-- keyword: value -->` when the line is such a directive.
std::optional<std::string_view> directive(std::string_view line, std::string_view keyword) {
    std::string_view inner = trim(line);
    if (!inner.starts_with("<!--") || !inner.ends_with("-->")) return std::nullopt;
    inner = trim(inner.substr(4, inner.size() - 7));
    if (!inner.starts_with(keyword) || inner.substr(keyword.size(), 1) != ":") return std::nullopt;
    return trim(inner.substr(keyword.size() + 1));
}

// Listings name files under the root, with '/' between the parts.
bool is_relative_path(std::string_view path) {
    if (path.empty() || path.front() == '/' || path.find('\\') != std::string_view::npos) return false;
    std::size_t begin = 0;
    while (begin <= path.size()) {
        const std::size_t slash = std::min(path.find('/', begin), path.size());
        const std::string_view part = path.substr(begin, slash - begin);
        if (part.empty() || part == "..") return false;
        begin = slash + 1;
    }
    return true;
}

std::size_t backtick_run(std::string_view text, std::size_t at) {
    return std::min(text.find_first_not_of('`', at), text.size()) - at;
}

// The line with `code spans` blanked out, so that an image shown as code is
// not taken for an embedded one. A span ends at a run of as many backticks.
std::string without_code_spans(std::string_view line) {
    std::string kept(line);
    std::size_t open = 0;
    while ((open = kept.find('`', open)) != std::string::npos) {
        const std::size_t run = backtick_run(kept, open);
        std::size_t close = kept.find('`', open + run);
        while (close != std::string::npos && backtick_run(kept, close) != run)
            close = kept.find('`', close + backtick_run(kept, close));
        if (close == std::string::npos) {  // unmatched: just backticks
            open += run;
            continue;
        }
        std::fill(kept.begin() + static_cast<std::ptrdiff_t>(open),
                  kept.begin() + static_cast<std::ptrdiff_t>(close + run), ' ');
        open = close + run;
    }
    return kept;
}

// Images that are files of the project: `![alt](figures/a.png "title")`.
void find_figures(std::string_view line, int number, std::vector<Figure>& figures) {
    const std::string text = without_code_spans(line);
    std::size_t at = 0;
    while ((at = text.find("![", at)) != std::string::npos) {
        const std::size_t open = text.find("](", at + 2);
        const std::size_t close = open == std::string::npos ? open : text.find(')', open + 2);
        if (close == std::string::npos) return;
        std::string_view target = trim(std::string_view(text).substr(open + 2, close - open - 2));
        target = target.substr(0, std::min(target.find_first_of(" \t"), target.size()));  // drop a title
        if (target.size() >= 2 && target.front() == '<' && target.back() == '>')
            target = target.substr(1, target.size() - 2);
        if (target.starts_with("./")) target.remove_prefix(2);
        const bool external = target.find("://") != std::string_view::npos || target.starts_with("data:");
        if (!target.empty() && !external) figures.push_back({number, std::string(target)});
        at = close + 1;
    }
}

// The directive on line i and its fence; i moves to the fence's last line.
void parse_listing(const std::vector<Line>& lines, std::size_t& i, std::string_view target, Book& book) {
    const int number = static_cast<int>(i) + 1;
    Listing listing;
    listing.line = number;
    listing.target = std::string(target);
    const std::size_t hash = target.find('#');
    listing.path = std::string(trim(target.substr(0, hash)));
    if (hash != std::string_view::npos) listing.anchor = std::string(trim(target.substr(hash + 1)));

    const std::string name = "listing `" + listing.target + "`";
    if (!is_relative_path(listing.path)) {
        add(book.problems, number, name + ": expected a path relative to the project root");
        return;
    }
    if (hash != std::string_view::npos && !is_anchor_name(listing.anchor)) {
        add(book.problems, number, name + ": expected an anchor name after '#'");
        return;
    }
    const std::optional<Fence> fence = i + 1 < lines.size() ? opening_fence(lines[i + 1].text) : std::nullopt;
    if (!fence) {
        add(book.problems, number, name + " is not followed directly by a fenced code block");
        return;
    }
    const std::optional<std::size_t> close = closing_line(lines, i + 1, *fence);
    if (!close) {
        add(book.problems, number + 1, "the code block of " + name + " is never closed");
        i = lines.size();
        return;
    }
    listing.fence = std::string(lines[i + 1].text);
    listing.body_begin = lines[i + 1].end;
    listing.body_end = lines[*close].begin;
    book.listings.push_back(std::move(listing));
    i = *close;
}

// --- checking -----------------------------------------------------------------

// The sources the listings name, each read and parsed once; a file's marker
// errors are reported the first time it is used.
class Sources {
public:
    Sources(const Project& project, std::vector<Problem>& problems)
        : project_(project), problems_(problems) {}

    const Source* get(const std::string& path) {
        auto found = cache_.find(path);
        if (found == cache_.end()) found = cache_.emplace(path, load(path)).first;
        return found->second ? &*found->second : nullptr;
    }

private:
    std::optional<Source> load(const std::string& path) {
        const std::optional<std::string> text = project_.read(path);
        if (!text) return std::nullopt;
        Source source = parse_source(*text);
        for (const MarkerError& error : source.errors)
            add(problems_, 0, path + ":" + std::to_string(error.line) + ": " + error.message);
        return source;
    }

    const Project& project_;
    std::vector<Problem>& problems_;
    std::map<std::string, std::optional<Source>> cache_;
};

std::string some_names(const Source& source) {
    std::string names;
    std::size_t shown = 0;
    for (const auto& [name, listing] : source.anchors) {
        if (shown == 6) return names + ", ...";
        names += (shown++ ? ", " : "") + name;
    }
    return names;
}

// What the listing's fence should hold, or nullopt (with a problem) if that
// cannot be known.
std::optional<std::string> resolve(const Listing& listing, Sources& sources, std::vector<Problem>& problems) {
    const std::string name = "listing `" + listing.target + "`";
    const Source* source = sources.get(listing.path);
    if (!source) {
        add(problems, listing.line, name + ": there is no file " + listing.path);
        return std::nullopt;
    }
    std::string expected;
    if (listing.anchor.empty()) {
        expected = source->whole;
    } else if (const auto found = source->anchors.find(listing.anchor); found != source->anchors.end()) {
        expected = found->second;
    } else {
        if (source->broken.contains(listing.anchor)) return std::nullopt;  // its marker error says why
        const std::string known =
            source->anchors.empty() ? "it has no anchors" : "it has " + some_names(*source);
        add(problems, listing.line,
            name + ": " + listing.path + " has no anchor `" + listing.anchor + "` (" + known + ")");
        return std::nullopt;
    }
    const std::optional<Fence> fence = opening_fence(listing.fence);
    for (const Line& line : split_lines(expected)) {
        if (closes(*fence, line.text)) {
            add(problems, listing.line, name + " has a line that would close its fence; use a longer fence");
            return std::nullopt;
        }
    }
    return expected;
}

// The first line where the book's copy and the source differ, as a diff.
Problem drift(const Listing& listing, std::string_view copy, std::string_view source) {
    const std::vector<Line> old_lines = split_lines(copy);
    const std::vector<Line> new_lines = split_lines(source);
    std::size_t k = 0;
    while (k < old_lines.size() && k < new_lines.size() && old_lines[k].text == new_lines[k].text) ++k;
    const auto shown = [k](const std::vector<Line>& lines) {
        return k < lines.size() ? std::string(lines[k].text) : std::string("<end of listing>");
    };
    const std::string book_line = shown(old_lines);
    const std::string source_line = shown(new_lines);
    std::string message = "listing `" + listing.target + "` differs from the source at book.md:" +
                          std::to_string(listing.line + 2 + static_cast<int>(k));
    if (without_whitespace(book_line) == without_whitespace(source_line)) message += " (in whitespace only)";
    return {listing.line, message, "- book:   " + book_line + "\n+ source: " + source_line};
}

// Two digits, an underscore and a slug: "04_importance".
bool is_chapter_folder(std::string_view name) {
    return name.size() > 3 && std::isdigit(static_cast<unsigned char>(name[0])) &&
           std::isdigit(static_cast<unsigned char>(name[1])) && name[2] == '_';
}

int check_chapters(const Book& book, const Project& project, std::vector<Problem>& problems) {
    std::set<std::string, std::less<>> folders;
    for (const std::string& folder : project.chapter_folders)
        if (is_chapter_folder(folder)) folders.insert(folder);

    std::map<std::string, int, std::less<>> sections;  // folder -> line of its marker
    for (const ChapterMarker& marker : book.chapters) {
        const auto [first, inserted] = sections.emplace(marker.folder, marker.line);
        if (!inserted)
            add(problems, marker.line,
                "chapter " + marker.folder + " has a second section here (the first is at book.md:" +
                    std::to_string(first->second) + ")");
        else if (!folders.contains(marker.folder))
            add(problems, marker.line,
                "chapter marker " + marker.folder + " has no folder chapters/" + marker.folder +
                    "/ with a main.cpp");
    }
    for (const std::string& folder : folders)
        if (!sections.contains(folder))
            add(problems, 0,
                "chapters/" + folder + "/ has no section in book.md (put <!-- chapter: " + folder +
                    " --> on the line before its heading)");
    return static_cast<int>(folders.size());
}

int check_figures(const Book& book, const Project& project, std::vector<Problem>& problems) {
    std::set<std::string, std::less<>> embedded;
    for (const Figure& figure : book.figures) {
        if (embedded.contains(figure.path)) continue;
        embedded.insert(figure.path);
        if (!project.exists(figure.path))
            add(problems, figure.line, "figure " + figure.path + " does not exist");
    }
    for (const std::string& name : project.figure_files) {
        if (name.starts_with(".")) continue;  // .gitkeep and the like are not figures
        const std::string path = "figures/" + name;
        if (!embedded.contains(path))
            add(problems, 0,
                path + " is not embedded in book.md (embed it as ![...](" + path + ") or delete it)");
    }
    return static_cast<int>(embedded.size());
}

// Problems in the order of book.md, then those without a line.
void sort_problems(std::vector<Problem>& problems) {
    const auto key = [](const Problem& problem) { return std::pair(problem.line == 0, problem.line); };
    std::stable_sort(problems.begin(), problems.end(),
                     [&key](const Problem& a, const Problem& b) { return key(a) < key(b); });
}

}  // namespace

std::string to_string(const Problem& problem) {
    std::string text = problem.line > 0 ? "book.md:" + std::to_string(problem.line) + ": " : "";
    text += problem.message;
    for (const Line& line : split_lines(problem.detail)) text += "\n    " + std::string(line.text);
    return text;
}

std::string dedent(std::string_view lines) {
    const std::vector<Line> split = split_lines(lines);
    std::optional<std::string_view> common;  // none while all lines are blank
    for (const Line& line : split) {
        if (is_blank(line.text)) continue;
        const std::string_view indent = line.text.substr(0, line.text.find_first_not_of(" \t"));
        if (!common) {
            common = indent;
            continue;
        }
        std::size_t n = 0;
        while (n < common->size() && n < indent.size() && (*common)[n] == indent[n]) ++n;
        common = common->substr(0, n);
    }
    const std::size_t indent = common ? common->size() : 0;
    std::string result;
    for (const Line& line : split) {
        if (!is_blank(line.text)) result += line.text.substr(indent);
        result += '\n';
    }
    return result;
}

Source parse_source(std::string_view text) {
    Source source;
    std::map<std::string, OpenAnchor, std::less<>> open;
    std::map<std::string, int, std::less<>> first_seen;  // name -> line of its ANCHOR
    const auto error = [&source](int line, std::string message) {
        source.errors.push_back({line, std::move(message)});
    };

    int number = 0;
    for (const Line& line : split_lines(text)) {
        ++number;
        const std::optional<Marker> marker = parse_marker(line.text);
        if (!marker) {
            source.whole += std::string(line.text) + '\n';
            for (auto& [name, anchor] : open) anchor.text += std::string(line.text) + '\n';
            continue;
        }
        const std::string name(marker->name);
        const std::string keyword = marker->end ? "ANCHOR_END" : "ANCHOR";
        if (!is_anchor_name(name)) {
            error(number, keyword + " needs a name of letters, digits, '-', '_' or '.', got `" + name + "`");
        } else if (!marker->end) {
            if (const auto seen = first_seen.find(name); seen != first_seen.end()) {
                error(number, "anchor " + name + " is defined twice (first at line " +
                                  std::to_string(seen->second) + ")");
                source.broken.insert(name);
                source.anchors.erase(name);
                open.erase(name);
            } else {
                first_seen.emplace(name, number);
                open.emplace(name, OpenAnchor{number, ""});
            }
        } else if (const auto found = open.find(name); found != open.end()) {
            source.anchors.emplace(name, dedent(found->second.text));
            open.erase(found);
        } else if (!source.broken.contains(name)) {
            error(number, "ANCHOR_END: " + name + " has no ANCHOR: " + name + " before it");
        }
    }
    for (const auto& [name, anchor] : open) {
        error(anchor.line, "anchor " + name + " is never closed (no ANCHOR_END: " + name + ")");
        source.broken.insert(name);
    }
    std::stable_sort(source.errors.begin(), source.errors.end(),
                     [](const MarkerError& a, const MarkerError& b) { return a.line < b.line; });
    source.whole = dedent(source.whole);
    return source;
}

Book parse_book(std::string_view text) {
    Book book;
    const std::vector<Line> lines = split_lines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int number = static_cast<int>(i) + 1;
        const std::string_view line = lines[i].text;
        if (const std::optional<Fence> fence = opening_fence(line)) {
            // An ordinary code block: whatever it shows is not used.
            const std::optional<std::size_t> close = closing_line(lines, i, *fence);
            if (!close) {
                add(book.problems, number, "this code block is never closed");
                break;
            }
            i = *close;
        } else if (const auto target = directive(line, "listing")) {
            parse_listing(lines, i, *target, book);
        } else if (const auto folder = directive(line, "chapter")) {
            book.chapters.push_back({number, std::string(*folder)});
            if (i + 1 >= lines.size() || !trim(lines[i + 1].text).starts_with("#"))
                add(book.problems, number,
                    "chapter marker " + std::string(*folder) +
                        " must be directly followed by the chapter's heading");
        } else {
            find_figures(line, number, book.figures);
        }
    }
    return book;
}

Report check_book(const Project& project) {
    Report report;
    const Book book = parse_book(project.book);
    report.problems = book.problems;
    Sources sources(project, report.problems);
    for (const Listing& listing : book.listings) {
        ++report.listings;
        const std::optional<std::string> expected = resolve(listing, sources, report.problems);
        const std::string_view copy =
            std::string_view(project.book).substr(listing.body_begin, listing.body_end - listing.body_begin);
        if (expected && copy != *expected) report.problems.push_back(drift(listing, copy, *expected));
    }
    report.chapters = check_chapters(book, project, report.problems);
    report.figures = check_figures(book, project, report.problems);
    sort_problems(report.problems);
    return report;
}

Update update_book(const Project& project) {
    Update update;
    const Book book = parse_book(project.book);
    update.problems = book.problems;
    Sources sources(project, update.problems);
    const std::string_view text = project.book;
    std::size_t done = 0;  // text up to here is in update.book
    for (const Listing& listing : book.listings) {
        ++update.listings;
        const std::optional<std::string> expected = resolve(listing, sources, update.problems);
        const std::string_view copy = text.substr(listing.body_begin, listing.body_end - listing.body_begin);
        update.book += text.substr(done, listing.body_begin - done);
        if (expected && copy != *expected) {
            update.book += *expected;
            ++update.changed;
        } else {
            update.book += copy;
        }
        done = listing.body_end;
    }
    update.book += text.substr(done);
    sort_problems(update.problems);
    return update;
}

}  // namespace mc::book
