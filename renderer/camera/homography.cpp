#include "renderer/camera/homography.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <vector>

#include "base/atomic_file.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "renderer/image_sink.h"

namespace modescope {

Eigen::Matrix2d Homography::Jacobian(const Eigen::Vector2d& p) const {
  const Eigen::Vector3d q = Project(p);
  Eigen::Matrix2d j;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) j(r, c) = (m(r, c) * q.z() - q(r) * m(2, c)) / (q.z() * q.z());
  }
  return j;
}

double Homography::LocalScale(const Eigen::Vector2d& p) const { return std::sqrt(std::abs(Jacobian(p).determinant())); }

Homography Homography::Inverse() const { return {m.inverse()}; }

Homography Homography::Normalized() const {
  if (std::abs(m(2, 2)) > 1e-12) return {m / m(2, 2)};
  return {m / m.norm()};
}

void CheckHomography(const Homography& h, const std::string& what) {
  if (!h.m.allFinite()) throw UserError(what + ": the homography has a non-finite entry");
  const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(h.m).singularValues();
  if (!(s(0) > 0) || s(2) / s(0) < 1e-12) throw UserError(what + ": the homography is singular");
}

Homography ParseHomography(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  std::vector<double> v;
  int line_no = 0, rows = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& ch : line) {
      if (ch == ',' || ch == '\t' || ch == '\r') ch = ' ';
    }
    std::istringstream fields(line);
    std::string f;
    int count = 0;
    while (fields >> f) {
      char* end = nullptr;
      const double x = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || *end != '\0' || !std::isfinite(x)) {
        // At most 24 characters of the token: a mangled file may hold a line of megabytes.
        const std::string shown = f.size() > 24 ? f.substr(0, 24) + "..." : f;
        throw UserError(path + ":" + std::to_string(line_no) + ": expected a number, got \"" + shown + "\"");
      }
      v.push_back(x);
      ++count;
    }
    if (count == 0) continue;
    if (count != 3 || ++rows > 3) {
      throw UserError(path + ":" + std::to_string(line_no) + ": expected 3 rows of 3 numbers (a 3x3 homography)");
    }
  }
  if (rows != 3) throw UserError(path + ": expected 3 rows of 3 numbers (a 3x3 homography), found " + std::to_string(rows));
  Homography h;
  for (int i = 0; i < 9; ++i) h.m(i / 3, i % 3) = v[i];
  CheckHomography(h, path);
  return h;
}

Homography ReadHomographyFile(const std::string& path) {
  return ParseHomography(ReadTextFile(path, "the homography file"), path);
}

void WriteHomographyFile(const std::string& path, const Homography& h, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out.precision(12);
  const Homography n = h.Normalized();
  for (int r = 0; r < 3; ++r) out << n.m(r, 0) << " " << n.m(r, 1) << " " << n.m(r, 2) << "\n";
  WriteFileAtomically(path, out.str());
}

}  // namespace modescope
