// Corrupt PCD / PLY input never crashes and always ends in either a cloud or
// INVALID_ARGUMENT naming the prefix with a message. Run under
// -fsanitize=address,undefined to check the "never crashes" half properly.
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::IsInvalidArgument;

constexpr const char* kPrefix = "upload.cloud";

struct Sample {
  std::string name;
  std::string bytes;
  CloudFileFormat format;
  bool binary;              // any truncation of the data must fail
  std::size_t data_offset;  // first byte after the header
  std::size_t data_end;     // PCL's compressed files carry trailing bytes after the data
};

std::size_t DataOffset(const std::string& bytes, CloudFileFormat format) {
  const std::size_t at = bytes.find(format == CloudFileFormat::kPcd ? "\nDATA " : "end_header");
  return at == std::string::npos ? 0 : bytes.find('\n', at + 1) + 1;
}

Sample Make(std::string name, std::string bytes, CloudFileFormat format, bool binary) {
  const std::size_t offset = DataOffset(bytes, format);
  std::size_t end = bytes.size();
  if (bytes.find("DATA binary_compressed\n") != std::string::npos && offset + 8 <= bytes.size()) {
    std::uint32_t compressed = 0;
    std::memcpy(&compressed, bytes.data() + offset, 4);
    end = std::min<std::size_t>(end, offset + 8 + compressed);
  }
  return {std::move(name), std::move(bytes), format, binary, offset, end};
}

std::vector<Sample> SmallSamples() {
  const PointCloud c = testing::MakeTestCloud(6, 5, true, true);
  return {Make("pcd_ascii", WritePcd(c, PcdEncoding::kAscii), CloudFileFormat::kPcd, false),
          Make("pcd_binary", WritePcd(c, PcdEncoding::kBinary), CloudFileFormat::kPcd, true),
          Make("pcd_compressed", WritePcd(c, PcdEncoding::kBinaryCompressed), CloudFileFormat::kPcd,
               true),
          Make("ply_ascii", WritePly(c, PlyEncoding::kAscii), CloudFileFormat::kPly, false),
          Make("ply_binary", WritePly(c, PlyEncoding::kBinaryLittleEndian), CloudFileFormat::kPly,
               true),
          Make("ply_faces_first",
               std::string("ply\nformat binary_big_endian 1.0\nelement face 2\n"
                           "property list uchar int vertex_indices\nelement vertex 1\n"
                           "property float x\nproperty float y\nproperty float z\nend_header\n") +
                   std::string("\x01\x00\x00\x00\x07\x00", 6) + std::string(12, '\x3f'),
               CloudFileFormat::kPly, true)};
}

// The seven real files. Under CI=true each one that is missing fails the
// calling test; elsewhere its path is added to `missing` (the test runs on
// what there is and then reports itself skipped, see SkipIfMissing).
std::vector<Sample> RealSamples(std::vector<std::string>& missing) {
  struct File {
    const char* path;
    bool binary;
  };
  const File files[] = {{"clouds/pcl/table_scene_mug_stereo_textured.pcd", true},
                        {"clouds/pcl/milk.pcd", true},
                        {"clouds/pcl/alignment_prerejective/chef.pcd", true},
                        {"clouds/gpd/krylon.pcd", false},
                        {"clouds/gpd/table_mug.pcd", false},
                        {"meshes/stanford_bunny/reconstruction/bun_zipper_res4.ply", false},
                        {"meshes/stanford_bunny/data/bun000.ply", false}};
  std::vector<Sample> out;
  for (const File& f : files) {
    const auto path = testing::DataPath(f.path);
    if (!std::filesystem::exists(path)) {
      if (testing::InCi()) {
        ADD_FAILURE() << "required data file missing (CI=true): " << path.string();
      } else {
        missing.push_back(path.string());
      }
      continue;
    }
    const CloudFileFormat format =
        path.extension() == ".ply" ? CloudFileFormat::kPly : CloudFileFormat::kPcd;
    out.push_back(Make(f.path, testing::ReadFileBytes(path), format, f.binary));
  }
  return out;
}

// Outside CI, after a test ran on what there was: marks it skipped (GTEST_SKIP
// from a helper still marks the test) when real files were missing, so that a
// run without them does not report the whole test as passed.
void SkipIfMissing(const std::vector<std::string>& missing) {
  if (missing.empty()) return;
  std::string names;
  for (const std::string& m : missing) names.append(" ").append(m);
  GTEST_SKIP() << "data files missing, set GRASP_DATA_DIR:" << names;
}

// Either a consistent cloud or a proper INVALID_ARGUMENT.
::testing::AssertionResult IsCleanResult(const Result<PointCloud>& r) {
  if (r.ok()) {
    if (!r->IsConsistent()) return ::testing::AssertionFailure() << "inconsistent cloud";
    return ::testing::AssertionSuccess();
  }
  return IsInvalidArgument(r, kPrefix);
}

Result<PointCloud> Read(const Sample& s, std::string_view bytes) {
  return ReadCloudFile(bytes, s.format, kPrefix);
}

TEST(CorruptInputTest, TruncationAtManyLengths) {
  std::vector<std::string> missing;
  std::vector<Sample> samples = RealSamples(missing);
  for (Sample& s : SmallSamples()) samples.push_back(std::move(s));
  for (const Sample& s : samples) {
    ASSERT_GT(s.data_offset, 0u) << s.name;
    std::vector<std::size_t> lengths = {0,
                                        1,
                                        5,
                                        s.data_offset - 1,
                                        s.data_offset,
                                        s.data_offset + 1,
                                        s.data_offset + 7,
                                        s.bytes.size() - 1};
    for (int k = 1; k < 16; ++k) lengths.push_back(s.bytes.size() * k / 16);
    // The start of the last line: cutting before it loses at least one point.
    const std::size_t last_line = s.bytes.rfind('\n', s.bytes.size() - 2) + 1;
    for (const std::size_t len : lengths) {
      if (len >= s.bytes.size()) continue;
      const Result<PointCloud> r = Read(s, std::string_view(s.bytes).substr(0, len));
      ASSERT_TRUE(IsCleanResult(r)) << s.name << " cut at " << len;
      const bool must_fail = len < s.data_offset || (s.binary && len < s.data_end) ||
                             (s.format == CloudFileFormat::kPcd && len < last_line);
      if (must_fail) {
        EXPECT_FALSE(r.ok()) << s.name << " cut at " << len;
      }
    }
  }
  SkipIfMissing(missing);
}

TEST(CorruptInputTest, HeaderByteFlips) {
  std::vector<Sample> samples = SmallSamples();
  std::vector<std::string> missing;
  for (Sample& s : RealSamples(missing)) {
    // Every flip re-reads the whole file: keep to the small ones and the one
    // compressed organized scene.
    if (s.bytes.size() < 300'000 || s.name.find("table_scene") != std::string::npos) {
      samples.push_back(std::move(s));
    }
  }
  for (const Sample& s : samples) {
    const std::size_t header = std::min<std::size_t>(s.data_offset, 600);
    for (std::size_t pos = 0; pos < header; ++pos) {
      for (const char replacement : {'\xff', '9', ' ', '\n', '\0'}) {
        std::string mutated = s.bytes;
        if (mutated[pos] == replacement) continue;
        mutated[pos] = replacement;
        ASSERT_TRUE(IsCleanResult(Read(s, mutated))) << s.name << " byte " << pos;
      }
    }
  }
  SkipIfMissing(missing);
}

TEST(CorruptInputTest, LzfDataByteFlips) {
  for (const char* name :
       {"clouds/pcl/table_scene_mug_stereo_textured.pcd", "clouds/pcl/milk.pcd"}) {
    const auto path = testing::DataPath(name);
    GRASPD_REQUIRE_DATA(path);
    const Sample s = Make(name, testing::ReadFileBytes(path), CloudFileFormat::kPcd, true);
    std::mt19937 rng(11);
    // The two size words first, then the LZF stream itself.
    for (std::size_t pos = s.data_offset; pos < s.data_offset + 8; ++pos) {
      std::string mutated = s.bytes;
      mutated[pos] ^= 0x40;
      const Result<PointCloud> r = Read(s, mutated);
      EXPECT_TRUE(IsInvalidArgument(r, kPrefix)) << name << " size byte " << pos;
    }
    for (int trial = 0; trial < 300; ++trial) {
      std::string mutated = s.bytes;
      const std::size_t pos = s.data_offset + 8 + rng() % (s.bytes.size() - s.data_offset - 8);
      mutated[pos] = static_cast<char>(rng());
      ASSERT_TRUE(IsCleanResult(Read(s, mutated))) << name << " byte " << pos;
    }
  }
}

TEST(CorruptInputTest, RandomMutationsOfSmallFiles) {
  std::mt19937 rng(1234);
  for (const Sample& s : SmallSamples()) {
    for (int trial = 0; trial < 3000; ++trial) {
      std::string m = s.bytes;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t pos = rng() % m.size();
        // Rebuilt by concatenation: GCC 12 warns falsely (-Wrestrict) on in-place edits.
        const char c = "0123456789 \n-.e\xff"[rng() % 16];
        switch (rng() % 3) {
          case 0:
            m[pos] = static_cast<char>(rng());
            break;
          case 1:
            m = m.substr(0, pos) + m.substr(pos + 1);
            break;
          default:
            m = m.substr(0, pos) + c + m.substr(pos);
            break;
        }
        if (m.empty()) m.push_back('x');
      }
      ASSERT_TRUE(IsCleanResult(Read(s, m))) << s.name << " trial " << trial;
    }
  }
}

Result<PointCloud> Pcd(const std::string& bytes) { return ReadPcd(bytes, kPrefix); }
Result<PointCloud> Ply(const std::string& bytes) { return ReadPly(bytes, kPrefix); }

::testing::AssertionResult FailsWith(const Result<PointCloud>& r, const std::string& words) {
  ::testing::AssertionResult ok = IsInvalidArgument(r, kPrefix);
  if (!ok) return ok;
  if (r.error().message.find(words) == std::string::npos) {
    return ::testing::AssertionFailure()
           << "message '" << r.error().message << "' lacks '" << words << "'";
  }
  return ::testing::AssertionSuccess();
}

const std::string kXyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

TEST(CorruptInputTest, AbsurdAndInconsistentPcdHeaders) {
  const std::string body(64, '\0');
  const std::string huge = kXyz + "WIDTH 4000000000\nHEIGHT 1\nPOINTS 4000000000\nDATA ";
  EXPECT_TRUE(FailsWith(Pcd(huge + "binary\n" + body), "expected POINTS"));
  EXPECT_TRUE(FailsWith(Pcd(huge + "ascii\n1 2 3\n"), "cannot hold"));
  EXPECT_TRUE(FailsWith(Pcd(huge + "binary_compressed\n" + body), "size"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 4000000000\nHEIGHT 4000000000\nDATA binary\n" + body),
                        "expected POINTS"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 99999999999\nDATA ascii\n"), "WIDTH"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 99999999999999999999999\nDATA ascii\n"), "WIDTH"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 2\nHEIGHT 0\nDATA ascii\n"), "HEIGHT"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n"), "disagrees"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH -2\nDATA ascii\n"), "WIDTH"));
  EXPECT_TRUE(FailsWith(Pcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 4000000000 1\n"
                            "WIDTH 1\nDATA binary\n" +
                            body),
                        "COUNT"));
  EXPECT_TRUE(
      FailsWith(Pcd("FIELDS x y z\nSIZE 4 3 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n"), "SIZE"));
  EXPECT_TRUE(
      FailsWith(Pcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F X F\nWIDTH 1\nDATA ascii\n"), "TYPE"));
  EXPECT_TRUE(FailsWith(Pcd("FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n"), "SIZE"));
  EXPECT_TRUE(FailsWith(Pcd("FIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n"), "'x'"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 1\nHEIGHT 1\nPOINTS 1\n"), "no DATA line"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 1\nDATA zip\n"), "DATA"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "DATA ascii\n"), "WIDTH"));
  EXPECT_TRUE(FailsWith(Pcd(""), "empty"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 2\nDATA ascii\n1 2 3\n"), "POINTS 2"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 1\nDATA ascii\n1 2 banana\n"), "banana"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 1\nDATA ascii\n1 2 3 4\n"), "more than 3"));
  EXPECT_TRUE(FailsWith(Pcd(kXyz + "WIDTH 4\nDATA binary\n" + std::string(47, '\0')), "47 bytes"));
}

std::string Words(std::uint32_t a, std::uint32_t b) {
  std::string s(8, '\0');
  std::memcpy(s.data(), &a, 4);
  std::memcpy(s.data() + 4, &b, 4);
  return s;
}

TEST(CorruptInputTest, LyingCompressedSizes) {
  const std::string head = kXyz + "WIDTH 4\nDATA binary_compressed\n";
  EXPECT_TRUE(FailsWith(Pcd(head), "too short"));
  EXPECT_TRUE(FailsWith(Pcd(head + Words(100, 48) + std::string(10, '\0')), "exceeds"));
  EXPECT_TRUE(FailsWith(Pcd(head + Words(4, 47) + std::string(4, '\0')), "uncompressed size 47"));
  // 48 bytes cannot come out of a 0-byte stream.
  EXPECT_TRUE(FailsWith(Pcd(head + Words(0, 48)), "cannot hold"));
  // A valid size pair around a stream that decodes short.
  EXPECT_TRUE(FailsWith(Pcd(head + Words(2, 48) + std::string("\x00\x01", 2)), "LZF"));
}

const std::string kPlyXyz = "property float x\nproperty float y\nproperty float z\n";

TEST(CorruptInputTest, AbsurdAndMalformedPlyHeaders) {
  EXPECT_TRUE(FailsWith(
      Ply("ply\nformat ascii 1.0\nelement vertex 4000000000\n" + kPlyXyz + "end_header\n1 2 3\n"),
      "cannot fit"));
  EXPECT_TRUE(FailsWith(Ply("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n" +
                            kPlyXyz + "end_header\n" + std::string(24, '\0')),
                        "cannot fit"));
  // A face list claiming four billion entries before the vertices.
  EXPECT_TRUE(FailsWith(
      Ply("ply\nformat binary_little_endian 1.0\nelement face 1\n"
          "property list uint int vertex_indices\nelement vertex 1\n" +
          kPlyXyz + "end_header\n" + std::string("\x00\x28\x6b\xee", 4) + std::string(12, '\0')),
      "face"));
  EXPECT_TRUE(FailsWith(Ply("ply\nformat ascii 1.0\nelement face 1\n"
                            "property list uchar int vertex_indices\nelement vertex 1\n" +
                            kPlyXyz + "end_header\n4000000000 1 2\n1 2 3\n"),
                        "face"));
  // Elements without properties take no bytes, whatever their count, and are skipped at once.
  EXPECT_TRUE(
      Ply("ply\nformat ascii 1.0\nelement nothing 18446744073709551615\nelement vertex 1\n" +
          kPlyXyz + "end_header\n1 2 3\n")
          .ok());
  EXPECT_TRUE(FailsWith(Ply("ply\nformat ascii 1.0\nelement vertex 1\n" + kPlyXyz), "end_header"));
  EXPECT_TRUE(
      FailsWith(Ply("ply\nelement vertex 1\n" + kPlyXyz + "end_header\n1 2 3\n"), "format"));
  EXPECT_TRUE(FailsWith(Ply("ply\nformat ascii 1.0\nproperty float x\nend_header\n"), "element"));
  EXPECT_TRUE(FailsWith(Ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\n"
                            "end_header\n1\n"),
                        "property"));
  EXPECT_TRUE(FailsWith(Ply("ply\nformat ascii 1.0\nelement vertex 1\n"
                            "property list float int x\nend_header\n1\n"),
                        "property"));
  EXPECT_TRUE(FailsWith(Ply("ply\nformat ascii 2.0\n"), "format"));
  EXPECT_TRUE(FailsWith(Ply("plyx\n"), "ply"));
  EXPECT_TRUE(FailsWith(Ply(""), "empty"));
  EXPECT_TRUE(FailsWith(
      Ply("ply\nformat ascii 1.0\nelement vertex 2\n" + kPlyXyz + "end_header\n1.5 2.5 3.5\n4 5\n"),
      "vertex 1 property 'z'"));
  EXPECT_TRUE(FailsWith(
      Ply("ply\nformat ascii 1.0\nelement vertex 1\n" + kPlyXyz + "end_header\n1 2 x3\n"), "x3"));
}

}  // namespace
}  // namespace graspd
