#pragma once
// Reading a whole input file, with the one error a user should see when it cannot be read.
#include <string>

namespace modescope {

// The bytes of `path`. Throws UserError "PATH: cannot read WHAT (reason)" when it is missing,
// a folder or unreadable; `what` says what the file was meant to be ("the homography file").
std::string ReadWholeFile(const std::string& path, const std::string& what = "the file");

// The same for a text file, without a leading UTF-8 byte-order mark (EF BB BF): editors on some
// systems write one, and it is not part of the text.
std::string ReadTextFile(const std::string& path, const std::string& what = "the file");

// `text` without a leading UTF-8 byte-order mark.
std::string WithoutByteOrderMark(std::string text);

}  // namespace modescope
