#include "core/data/sdf_samples.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace dtf {

namespace {
constexpr char kMagic[8] = {'D', 'T', 'F', 'S', 'D', 'F', '0', '1'};
constexpr size_t kHeaderBytes = 16;
static_assert(sizeof(float) == 4, "the .sdf format stores IEEE float32");

bool hostIsLittleEndian() {
  const uint32_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

void appendU32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
uint32_t readU32(const char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}
void appendFloats(std::string& out, const float* v, size_t n) {
  out.append(reinterpret_cast<const char*>(v), n * sizeof(float));
}
}  // namespace

void writeSdfSamples(const std::filesystem::path& file, const SdfSamples& samples) {
  if (!hostIsLittleEndian()) throw InputError(file.string(), "writing .sdf files needs a little-endian host");
  if (samples.sdf.size() != samples.points.size())
    throw InputError(file.string(), "sdf values (" + std::to_string(samples.sdf.size()) + ") and points (" +
                                        std::to_string(samples.points.size()) + ") differ in number");
  if (samples.surfaceNormals.size() != samples.surfacePoints.size())
    throw InputError(file.string(), "surface normals and surface points differ in number");
  std::string bytes(kMagic, sizeof(kMagic));
  appendU32(bytes, static_cast<uint32_t>(samples.points.size()));
  appendU32(bytes, static_cast<uint32_t>(samples.surfacePoints.size()));
  bytes.reserve(kHeaderBytes + samples.points.size() * 16 + samples.surfacePoints.size() * 24);
  for (size_t i = 0; i < samples.points.size(); ++i) {
    const float row[4] = {samples.points[i].x(), samples.points[i].y(), samples.points[i].z(), samples.sdf[i]};
    appendFloats(bytes, row, 4);
  }
  for (size_t i = 0; i < samples.surfacePoints.size(); ++i) {
    const Eigen::Vector3f &p = samples.surfacePoints[i], &n = samples.surfaceNormals[i];
    const float row[6] = {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()};
    appendFloats(bytes, row, 6);
  }
  writeBytesAtomically(file, bytes);
}

SdfSamples readSdfSamples(const std::filesystem::path& file) {
  const std::string where = file.string();
  if (!hostIsLittleEndian()) throw InputError(where, "reading .sdf files needs a little-endian host");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where, "cannot open SDF sample file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError(where, bytes.size() < sizeof(kMagic) ? "too short for an .sdf header (truncated?)"
                                                          : "not an .sdf file (bad magic, expected DTFSDF01)");
  const uint64_t n = readU32(bytes.data() + 8), m = readU32(bytes.data() + 12);
  const uint64_t expected = kHeaderBytes + n * 16 + m * 24;
  if (bytes.size() < expected)
    throw InputError(where, "truncated: header declares " + std::to_string(n) + " volume and " + std::to_string(m) +
                                " surface samples (" + std::to_string(expected) + " bytes) but the file has " +
                                std::to_string(bytes.size()) + " bytes");
  if (bytes.size() > expected)
    throw InputError(where, std::to_string(bytes.size() - expected) + " unexpected bytes after the declared samples");
  SdfSamples s;
  s.points.resize(n);
  s.sdf.resize(n);
  s.surfacePoints.resize(m);
  s.surfaceNormals.resize(m);
  const char* p = bytes.data() + kHeaderBytes;
  for (uint64_t i = 0; i < n; ++i, p += 16) {
    float row[4];
    std::memcpy(row, p, 16);
    s.points[i] = Eigen::Vector3f(row[0], row[1], row[2]);
    s.sdf[i] = row[3];
  }
  for (uint64_t i = 0; i < m; ++i, p += 24) {
    float row[6];
    std::memcpy(row, p, 24);
    s.surfacePoints[i] = Eigen::Vector3f(row[0], row[1], row[2]);
    s.surfaceNormals[i] = Eigen::Vector3f(row[3], row[4], row[5]);
  }
  return s;
}

}  // namespace dtf
