#include "fatalError.H"

namespace sph
{
std::string SourceLocation::str() const
{
    if (file.empty()) return "";
    std::string s = file;
    if (firstLine > 0)
    {
        s += ":" + std::to_string(firstLine);
        if (lastLine > firstLine) s += "-" + std::to_string(lastLine);
    }
    return s;
}

static std::string compose(const std::string& title, const std::string& message,
                           const SourceLocation& where)
{
    std::string s = "--> FATAL ERROR: " + title + "\n    " + message;
    if (!where.file.empty()) s += "\n    in " + where.str();
    return s;
}

FatalError::FatalError(std::string title, std::string message, SourceLocation where)
    : std::runtime_error(compose(title, message, where)),
      title_(std::move(title)), message_(std::move(message)), where_(std::move(where))
{}
}
