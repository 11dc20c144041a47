#include "common/body_model/npz_reader.h"

#include <cmath>

#include "tests/common/body_model/npz_test_writer.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ScratchDir;
using testing_npz::NpyBytes;
using testing_npz::NpyHeaderBytes;
using testing_npz::NpzWriter;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// One array of every dtype numpy writes for the SMPL-X files (and a few more).
NpzWriter EveryDtype() {
  NpzWriter w;
  w.Add("f8", "<f8", {2, 3}, {0.5, -1.25, 3e-9, 1e10, -0.0, 7.0});
  w.Add("f4", "<f4", {4}, {0.5, -2.0, 1.5, 100.25});
  w.Add("i8", "<i8", {3}, {-5, 0, 4294967295.0});
  w.Add("i4", "<i4", {2, 2}, {-1, 2, -3, 2147483647});
  w.Add("u4", "<u4", {3}, {0, 7, 4294967295.0});
  w.Add("u8", "<u8", {2}, {1, 9007199254740992.0});
  w.Add("u1", "|u1", {3}, {0, 128, 255});
  w.Add("b1", "|b1", {4}, {1, 0, 0, 1});
  w.Add("scalar", "<f8", {}, {2.5});
  w.Add("empty", "<f8", {0, 3}, {});
  return w;
}

void ExpectEveryDtype(const NpzFile& npz) {
  EXPECT_THAT(npz.Names(), ElementsAre("f8", "f4", "i8", "i4", "u4", "u8", "u1", "b1", "scalar", "empty"));
  EXPECT_THAT(npz.Get("f8").shape, ElementsAre(2, 3));
  EXPECT_THAT(npz.Get("f8").values, ElementsAre(0.5, -1.25, 3e-9, 1e10, -0.0, 7.0));
  EXPECT_EQ(npz.Get("f8").dtype, "<f8");
  EXPECT_THAT(npz.Get("f4").values, ElementsAre(0.5, -2.0, 1.5, 100.25));
  EXPECT_THAT(npz.Get("i8").values, ElementsAre(-5, 0, 4294967295.0));
  EXPECT_THAT(npz.Get("i4").shape, ElementsAre(2, 2));
  EXPECT_THAT(npz.Get("i4").values, ElementsAre(-1, 2, -3, 2147483647));
  EXPECT_THAT(npz.Get("u4").values, ElementsAre(0, 7, 4294967295.0));
  EXPECT_THAT(npz.Get("u8").values, ElementsAre(1, 9007199254740992.0));
  EXPECT_THAT(npz.Get("u1").values, ElementsAre(0, 128, 255));
  EXPECT_THAT(npz.Get("b1").values, ElementsAre(1, 0, 0, 1));
  EXPECT_TRUE(npz.Get("scalar").shape.empty());
  EXPECT_THAT(npz.Get("scalar").values, ElementsAre(2.5));
  EXPECT_THAT(npz.Get("empty").shape, ElementsAre(0, 3));
  EXPECT_EQ(npz.Get("empty").size(), 0);
}

TEST(NpzReaderTest, ReadsStoredArraysOfEveryDtype) {
  ScratchDir dir;
  const std::string path = dir.Path("a.npz");
  EveryDtype().Write(path, {});
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_EQ(npz.path(), path);
  EXPECT_TRUE(npz.Has("f8"));
  EXPECT_FALSE(npz.Has("f8.npy"));
  EXPECT_FALSE(npz.Has("missing"));
  ExpectEveryDtype(npz);
}

TEST(NpzReaderTest, ReadsDeflatedArchives) {
  ScratchDir dir;
  const std::string path = dir.Path("a.npz");
  NpzWriter::Options options;
  options.deflate = true;
  EveryDtype().Write(path, options);
  ExpectEveryDtype(NpzFile::Read(path));
}

TEST(NpzReaderTest, ReadsZip64CentralDirectoryAndEndRecord) {
  ScratchDir dir;
  for (const bool deflate : {false, true}) {
    const std::string path = dir.Path(deflate ? "d.npz" : "s.npz");
    NpzWriter::Options options;
    options.deflate = deflate;
    options.zip64_central = true;
    options.zip64_end_record = true;
    EveryDtype().Write(path, options);
    ExpectEveryDtype(NpzFile::Read(path));
  }
}

TEST(NpzReaderTest, StreamsLargeArraysThroughInflateChunks) {
  // ~3.2 MB of poorly compressible doubles and int32s: several input and output chunks.
  const int n = 400000;
  std::vector<double> doubles(n), ints(n);
  for (int i = 0; i < n; ++i) {
    doubles[i] = std::sin(0.37 * i) * 1e3 + i;
    ints[i] = static_cast<double>((int64_t{i} * 7919) % 100003 - 50000);
  }
  ScratchDir dir;
  const std::string path = dir.Path("big.npz");
  NpzWriter::Options options;
  options.deflate = true;
  NpzWriter().Add("d", "<f8", {n / 4, 4}, doubles).Add("i", "<i4", {n}, ints).Write(path, options);
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_EQ(npz.Load("d").values, doubles);
  EXPECT_EQ(npz.Load("i").values, ints);
}

TEST(NpzReaderTest, HonoursFortranOrder) {
  std::vector<double> c3(2 * 3 * 4);
  for (size_t i = 0; i < c3.size(); ++i) c3[i] = static_cast<double>(i);
  ScratchDir dir;
  const std::string path = dir.Path("f.npz");
  NpzWriter()
      .Add("m", "<f8", {2, 3}, {1, 2, 3, 4, 5, 6}, /*fortran_order=*/true)
      .Add("t", "<i4", {2, 3, 4}, c3, /*fortran_order=*/true)
      .Add("v", "<f8", {3}, {1, 2, 3}, /*fortran_order=*/true)
      .Write(path, {});
  // The writer stores [[1,2,3],[4,5,6]] column-major: 1 4 2 5 3 6.
  EXPECT_EQ(testing_npz::NpyDataBytes("<f8", {2, 3}, {1, 2, 3, 4, 5, 6}, true),
            testing_npz::NpyDataBytes("<f8", {6}, {1, 4, 2, 5, 3, 6}, false));
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_TRUE(npz.Header("m").fortran_order);
  EXPECT_THAT(npz.Get("m").values, ElementsAre(1, 2, 3, 4, 5, 6));
  EXPECT_EQ(npz.Get("t").values, c3);
  EXPECT_THAT(npz.Get("t").shape, ElementsAre(2, 3, 4));
  EXPECT_THAT(npz.Get("v").values, ElementsAre(1, 2, 3));
}

TEST(NpzReaderTest, ReadsNpyVersions2And3) {
  ScratchDir dir;
  const std::string path = dir.Path("v.npz");
  NpzWriter()
      .AddRaw("v2.npy", NpyBytes("<f8", {2}, {1.5, 2.5}, false, 2))
      .AddRaw("v3.npy", NpyBytes("<i8", {1}, {-7}, false, 3))
      .AddRaw("v4.npy", NpyBytes("<i8", {1}, {-7}, false, 4))
      .Write(path, {});
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_THAT(npz.Get("v2").values, ElementsAre(1.5, 2.5));
  EXPECT_THAT(npz.Get("v3").values, ElementsAre(-7));
  EXPECT_IO_ERROR(npz.Get("v4"), AllOf(HasSubstr(path), HasSubstr("'v4.npy'"), HasSubstr("unsupported .npy version 4.0")));
}

TEST(NpzReaderTest, HeadersArePaddedLikeNumpys) {
  const std::string header = NpyHeaderBytes("<f8", {10475, 3}, false);
  EXPECT_EQ(header.size() % 64, 0u);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(NpyShapeString({10475, 3}), "(10475, 3)");
  EXPECT_EQ(NpyShapeString({45}), "(45,)");
  EXPECT_EQ(NpyShapeString({}), "()");
}

TEST(NpzReaderTest, ListsObjectArraysButRefusesToConvertThem) {
  ScratchDir dir;
  const std::string path = dir.Path("obj.npz");
  NpzWriter()
      .Add("a", "<f8", {1}, {3.0})
      .AddRaw("part2num.npy", NpyHeaderBytes("|O", {}, false) + "\x80\x02}q\x00.")
      .Write(path, {});
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_THAT(npz.Names(), ElementsAre("a", "part2num"));
  EXPECT_FALSE(npz.Header("part2num").supported);
  EXPECT_EQ(npz.Header("part2num").dtype, "|O");
  EXPECT_TRUE(npz.Header("a").supported);
  EXPECT_IO_ERROR(npz.Get("part2num"), AllOf(HasSubstr(path + ": entry 'part2num.npy': object array")));
  EXPECT_THAT(npz.Get("a").values, ElementsAre(3.0));
}

TEST(NpzReaderTest, RejectsUnsupportedDtypesNamingFileAndEntry) {
  ScratchDir dir;
  const std::string path = dir.Path("model.npz");
  NpzWriter()
      .AddRaw("shapedirs.npy", NpyHeaderBytes(">f8", {1}, false) + std::string(8, '\0'))
      .AddRaw("half.npy", NpyHeaderBytes("<f2", {1}, false) + std::string(2, '\0'))
      .AddRaw("text.npy", NpyHeaderBytes("<U5", {1}, false) + std::string(20, '\0'))
      .Write(path, {});
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_IO_ERROR(npz.Get("shapedirs"), HasSubstr(path + ": entry 'shapedirs.npy': unsupported dtype '>f8'"));
  EXPECT_IO_ERROR(npz.Get("half"), HasSubstr("entry 'half.npy': unsupported dtype '<f2'"));
  EXPECT_IO_ERROR(npz.Load("text"), HasSubstr("entry 'text.npy': unsupported dtype '<U5'"));
}

TEST(NpzReaderTest, CachesGetButNotLoad) {
  ScratchDir dir;
  const std::string path = dir.Path("c.npz");
  NpzWriter().Add("a", "<f8", {2}, {1, 2}).Write(path, {});
  NpzFile npz = NpzFile::Read(path);
  EXPECT_EQ(&npz.Get("a"), &npz.Get("a"));
  EXPECT_THAT(npz.Load("a").values, ElementsAre(1, 2));
  const NpzFile moved = std::move(npz);
  EXPECT_THAT(moved.Get("a").values, ElementsAre(1, 2));
}

TEST(NpzReaderTest, ReportsMissingFilesAndEntries) {
  ScratchDir dir;
  EXPECT_IO_ERROR(NpzFile::Read(dir.Path("none.npz")), AllOf(HasSubstr(dir.Path("none.npz")), HasSubstr("no such file")));
  EXPECT_IO_ERROR(NpzFile::Read(dir.Path("")), HasSubstr("is a directory"));
  const std::string path = dir.Path("a.npz");
  NpzWriter().Add("a", "<f8", {1}, {1}).Write(path, {});
  EXPECT_IO_ERROR(NpzFile::Read(path).Get("weights"),
                  HasSubstr(path + ": entry 'weights.npy': no such array in the archive"));
  EXPECT_IO_ERROR(NpzFile::Read(path).Header("weights"), HasSubstr("'weights.npy'"));
}

TEST(NpzReaderTest, ReportsFilesThatAreNotNpzArchives) {
  ScratchDir dir;
  const std::string pickle = dir.Write("model.pkl", std::string("\x80\x02}q\x00(U\x01") + std::string(40, 'x'));
  EXPECT_IO_ERROR(NpzFile::Read(pickle), AllOf(HasSubstr(pickle), HasSubstr("Python pickle")));
  const std::string npy = dir.Write("a.npy", NpyBytes("<f8", {1}, {1}));
  EXPECT_IO_ERROR(NpzFile::Read(npy), HasSubstr("single .npy array"));
  const std::string text = dir.Write("a.txt", "hello, this is not a zip archive at all");
  EXPECT_IO_ERROR(NpzFile::Read(text), HasSubstr("not an .npz (zip) archive"));
  const std::string tiny = dir.Write("tiny.npz", "PK");
  EXPECT_IO_ERROR(NpzFile::Read(tiny), HasSubstr(tiny));
}

TEST(NpzReaderTest, ReportsTruncatedArchives) {
  ScratchDir dir;
  const std::string full = EveryDtype().Bytes({});
  for (const size_t keep : {full.size() - 1, full.size() / 2, size_t{40}}) {
    const std::string path = dir.Write("cut.npz", full.substr(0, keep));
    EXPECT_IO_ERROR(NpzFile::Read(path), AllOf(HasSubstr(path), HasSubstr("truncated")));
  }
  // The directory intact, but an entry's data cut short: a shape larger than the data.
  const std::string path = dir.Path("short.npz");
  NpzWriter().AddRaw("a.npy", NpyHeaderBytes("<f8", {10}, false) + std::string(40, '\0')).Write(path, {});
  EXPECT_IO_ERROR(NpzFile::Read(path).Get("a"),
                  AllOf(HasSubstr(path + ": entry 'a.npy': truncated"), HasSubstr("(10,)"), HasSubstr("needs 80")));
}

TEST(NpzReaderTest, ReportsCorruptEntries) {
  ScratchDir dir;
  std::string bytes = NpzWriter().Add("a", "<f8", {4}, {1, 2, 3, 4}).Bytes({});
  const size_t data = bytes.find("\x93NUMPY") + 64;  // first data byte of the stored entry
  bytes[data + 3] ^= 0x5A;
  const std::string crc = dir.Write("crc.npz", bytes);
  EXPECT_IO_ERROR(NpzFile::Read(crc).Get("a"), HasSubstr(crc + ": entry 'a.npy': CRC-32 mismatch"));

  std::string method = NpzWriter().Add("a", "<f8", {1}, {1}).Bytes({});
  method[method.find("PK\x01\x02") + 10] = 12;  // bzip2, in the central directory
  const std::string bz = dir.Write("bz.npz", method);
  EXPECT_IO_ERROR(NpzFile::Read(bz), HasSubstr("entry 'a.npy': unsupported compression method 12"));

  NpzWriter::Options deflate;
  deflate.deflate = true;
  std::string garbled = NpzWriter().Add("a", "<f8", {64}, std::vector<double>(64, 1.0)).Bytes(deflate);
  const size_t local_data = 30 + 5 + 20;  // local header, "a.npy", zip64 extra
  for (size_t i = 0; i < 8; ++i) garbled[local_data + i] = static_cast<char>(0xFF);
  const std::string bad = dir.Write("bad.npz", garbled);
  EXPECT_IO_ERROR(NpzFile::Read(bad).Get("a"), HasSubstr(bad + ": entry 'a.npy':"));

  const std::string magic = dir.Path("magic.npz");
  NpzWriter().AddRaw("a.npy", "NOTNPY" + std::string(100, ' ')).Write(magic, {});
  EXPECT_IO_ERROR(NpzFile::Read(magic).Get("a"), HasSubstr("entry 'a.npy': not a .npy array (bad magic)"));

  const std::string header = dir.Path("header.npz");
  NpzWriter().AddRaw("a.npy", NpyHeaderBytes("<f8", {1}, false).replace(10, 8, "{'dexcr'") + std::string(8, '\0'))
      .Write(header, {});
  EXPECT_IO_ERROR(NpzFile::Read(header).Get("a"), HasSubstr("entry 'a.npy': malformed .npy header: no 'descr' key"));
}

TEST(NpzReaderTest, KeepsNamesWithoutNpySuffixAndSkipsFolders) {
  ScratchDir dir;
  const std::string path = dir.Path("n.npz");
  NpzWriter().AddRaw("folder/", "").Add("folder/x", "<f8", {1}, {4}).AddRaw("notes.txt", "hi").Write(path, {});
  const NpzFile npz = NpzFile::Read(path);
  EXPECT_THAT(npz.Names(), ElementsAre("folder/x", "notes.txt"));
  EXPECT_THAT(npz.Get("folder/x").values, ElementsAre(4));
  EXPECT_IO_ERROR(npz.Get("notes.txt"), HasSubstr("entry 'notes.txt'"));
}

}  // namespace
}  // namespace tcap
