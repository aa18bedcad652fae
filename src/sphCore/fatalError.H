// The one error type of the suite. Applications catch it at main(), print it
// and exit with code 1; nothing half-written is left behind.
#pragma once
#include <stdexcept>
#include <string>

namespace sph
{
struct SourceLocation
{
    std::string file;      // file the offending entry came from ("" when not from a file)
    int firstLine = 0;     // 1-based; 0 when unknown
    int lastLine = 0;      // last line of the entry (== firstLine for one-line entries)
    std::string str() const;  // "file:12" or "file:12-15" or "" when unknown
};

class FatalError : public std::runtime_error
{
public:
    // title: short kind of error ("Unknown keyword", "Bad geometry" ...)
    // message: what is wrong and what was expected, naming the keyword
    FatalError(std::string title, std::string message, SourceLocation where = {});

    const std::string& title() const { return title_; }
    const std::string& message() const { return message_; }
    const SourceLocation& where() const { return where_; }

private:
    std::string title_, message_;
    SourceLocation where_;
};
}
