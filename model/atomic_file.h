#pragma once
// Outputs are written under a temporary name beside the target and renamed
// into place, so a failure never leaves a half-written file.
#include <string>

namespace modescope {

// The temporary name used for `path`: same folder, same extension (so tools
// that pick a format by extension still work), a ".tmp-<pid>" infix.
std::string TemporaryPathFor(const std::string& path);

// Renames `tmp` onto `path`; throws UserError naming `path` on failure and removes tmp.
void CommitTemporary(const std::string& tmp, const std::string& path);

// Writes `content` to `path` atomically; throws UserError naming the path.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace modescope
