#pragma once
// Writing files so that nothing half-written is ever left behind.
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>

namespace mc {

// Writes the bytes to a temporary file beside `path`, then renames it into
// place. Throws std::runtime_error (naming the file) on any failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// Rows of comma-separated values with a header, written when save() is called.
class CsvWriter {
public:
    explicit CsvWriter(std::string header) {
        text_.precision(10);
        text_ << header << '\n';
    }

    template <class... Values>
    void row(const Values&... values) {
        std::size_t i = 0;
        ((text_ << (i++ ? "," : "") << values), ...);
        text_ << '\n';
    }
    void save(const std::filesystem::path& path) const { write_file_atomically(path, text_.str()); }

private:
    std::ostringstream text_;
};

}  // namespace mc
