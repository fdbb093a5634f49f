// Re-indenting compact JSON (see json_indent.hpp): one pass, a depth counter and whether the
// scan is inside a string; output in blocks of 1 MiB.

#include "actmap/execution/json_indent.hpp"

#include "actmap/errors.hpp"

#include <cerrno>
#include <cstdio>
#include <memory>

namespace actmap::execution {

namespace {

constexpr std::size_t kBlock = std::size_t{1} << 20;

/// Appends the indented text to `out`, calling flush() whenever it is large.
template <typename Flush>
void reindent(std::string_view in, int indent, std::string& out, Flush&& flush) {
    if (indent < 0)
        throw InputError("indent must be >= 0, got " + std::to_string(indent));
    const std::size_t step = static_cast<std::size_t>(indent);
    std::size_t depth = 0;
    auto newline = [&] {
        out += '\n';
        out.append(depth * step, ' ');
    };
    const std::size_t n = in.size();
    for (std::size_t i = 0; i < n; ++i) {
        const char c = in[i];
        switch (c) {
        case '"': {
            // A string, copied as it is up to its closing quote (escapes skipped over).
            std::size_t j = i + 1;
            while (j < n && in[j] != '"')
                j += in[j] == '\\' ? 2 : 1;
            if (j >= n)
                throw InputError("compact JSON: unterminated string");
            out.append(in.data() + i, j + 1 - i);
            i = j;
            break;
        }
        case '[':
        case '{':
            out += c;
            if (i + 1 < n && in[i + 1] == (c == '[' ? ']' : '}')) {
                out += in[++i]; // empty: [] or {}
                break;
            }
            ++depth;
            newline();
            break;
        case ']':
        case '}':
            if (depth == 0)
                throw InputError("compact JSON: unbalanced brackets");
            --depth;
            newline();
            out += c;
            break;
        case ',':
            out += ',';
            newline();
            break;
        case ':':
            out.append(": ", 2);
            break;
        case ' ':
        case '\n':
        case '\t':
        case '\r':
            throw InputError("compact JSON: whitespace outside a string");
        default:
            out += c;
        }
        if (out.size() >= kBlock)
            flush();
    }
    if (depth != 0)
        throw InputError("compact JSON: unbalanced brackets");
}

} // namespace

std::string indented_json(std::string_view compact, int indent) {
    std::string out;
    reindent(compact, indent, out, [] {});
    return out;
}

void write_indented_json(const std::string& path, std::string_view compact, int indent) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"),
                                                         &std::fclose);
    if (!file)
        throw WriteError(path, errno);
    std::string buf;
    buf.reserve(kBlock + 4096);
    int failed = 0; // the errno of the first failed write
    auto flush = [&] {
        if (failed == 0 && std::fwrite(buf.data(), 1, buf.size(), file.get()) != buf.size())
            failed = errno != 0 ? errno : EIO;
        buf.clear();
    };
    reindent(compact, indent, buf, flush);
    buf += '\n';
    flush();
    errno = 0;
    if (std::fclose(file.release()) != 0 && failed == 0)
        failed = errno != 0 ? errno : EIO;
    if (failed != 0)
        throw WriteError(path, failed);
}

} // namespace actmap::execution
