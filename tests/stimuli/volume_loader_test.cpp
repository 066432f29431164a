// Every format variant the loaders accept and every error they report, on small files
// written here byte by byte (expected voxels are the values the test itself encoded).

#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/export.hpp"
#include "depthcue/stimuli/volume_loader.hpp"
#include "temp_files.hpp"

#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <string>
#include <vector>
#include <zlib.h>

using namespace depthcue::stimuli;
using Catch::Matchers::Contains;
using depthcue::InputError;
using depthcue::IoError;
using depthcue::test::TempDir;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out);
}

std::string le16(std::uint16_t v) {
  return {static_cast<char>(v & 0xFF), static_cast<char>(v >> 8)};
}
std::string be16(std::uint16_t v) {
  return {static_cast<char>(v >> 8), static_cast<char>(v & 0xFF)};
}
std::string le32(float f) {
  const auto v = std::bit_cast<std::uint32_t>(f);
  std::string s;
  for (int i = 0; i < 4; ++i) {
    s += static_cast<char>((v >> (8 * i)) & 0xFF);
  }
  return s;
}
std::string be32(float f) {
  std::string s = le32(f);
  return {s[3], s[2], s[1], s[0]};
}

// gzip (NRRD) or zlib (MetaImage) streams, made with zlib's deflate here.
std::string deflateBytes(const std::string& data, bool gzip) {
  z_stream z{};
  REQUIRE(deflateInit2(&z, 6, Z_DEFLATED, gzip ? 16 + 15 : 15, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  std::string out(deflateBound(&z, static_cast<uLong>(data.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  REQUIRE(deflate(&z, Z_FINISH) == Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// 2 x 3 x 2 values 0..11, the test's reference content in every format.
std::string bytes12() {
  std::string s;
  for (int i = 0; i < 12; ++i) {
    s += static_cast<char>(10 * i + 5);
  }
  return s;
}
std::vector<std::uint8_t> expected12() {
  std::vector<std::uint8_t> v;
  for (int i = 0; i < 12; ++i) {
    v.push_back(static_cast<std::uint8_t>(10 * i + 5));
  }
  return v;
}

const std::vector<std::uint8_t>& u8(const VolumeData& v) {
  return std::get<std::vector<std::uint8_t>>(v.voxels);
}
const std::vector<std::uint16_t>& u16(const VolumeData& v) {
  return std::get<std::vector<std::uint16_t>>(v.voxels);
}
const std::vector<float>& f32(const VolumeData& v) {
  return std::get<std::vector<float>>(v.voxels);
}

const std::string kNrrd12 = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 2\nencoding: raw\n";

// bytes12() as two z slices of 6 bytes, in `first` and `second`.
void writeSlices(const fs::path& first, const fs::path& second) {
  const std::string all = bytes12();
  write(first, all.substr(0, 6));
  write(second, all.substr(6));
}

} // namespace

// ---------------------------------------------------------------------------------------- NRRD

TEST_CASE("an attached raw NRRD loads its bytes, sizes and spacings") {
  TempDir t;
  write(t / "a.nrrd", "NRRD0004\n# a comment\ntype: unsigned char\ndimension: 3\nsizes: 2 3 2\n"
                      "spacings: 0.5 0.25 2\ncontent:=free text\nencoding: raw\n\n" +
                          bytes12());
  const LoadedVolume loaded = loadNrrd(t / "a.nrrd");
  CHECK(loaded.volume.dims == glm::u32vec3(2, 3, 2));
  CHECK(loaded.volume.spacingMm == glm::dvec3(0.5, 0.25, 2.0));
  CHECK(u8(loaded.volume) == expected12());
  CHECK(loaded.info.format == "nrrd");
  CHECK(loaded.info.fileValueType == "uint8");
  CHECK(loaded.info.valueOffset == 0.0);
  CHECK(loaded.info.spacingNote.empty()); // the file gives its spacings
  CHECK(loaded.info.minValue == 5.0);
  CHECK(loaded.info.maxValue == 115.0);
}

TEST_CASE("NRRD headers with CRLF line ends load the same") {
  TempDir t;
  write(t / "crlf.nrrd", "NRRD0004\r\ntype: uchar\r\ndimension: 3\r\nsizes: 2 3 2\r\n"
                         "encoding: raw\r\n\r\n" +
                             bytes12());
  CHECK(u8(loadVolume(t / "crlf.nrrd")) == expected12());
}

TEST_CASE("every NRRD spelling of the supported types is recognised") {
  TempDir t;
  const std::vector<std::pair<std::string, VoxelType>> names = {
      {"uchar", VoxelType::UInt8},           {"unsigned char", VoxelType::UInt8},
      {"uint8", VoxelType::UInt8},           {"uint8_t", VoxelType::UInt8},
      {"signed char", VoxelType::UInt8},     {"int8", VoxelType::UInt8},
      {"short", VoxelType::UInt16},          {"short int", VoxelType::UInt16},
      {"signed short", VoxelType::UInt16},   {"int16", VoxelType::UInt16},
      {"int16_t", VoxelType::UInt16},        {"ushort", VoxelType::UInt16},
      {"unsigned short", VoxelType::UInt16}, {"unsigned short int", VoxelType::UInt16},
      {"uint16", VoxelType::UInt16},         {"uint16_t", VoxelType::UInt16},
      {"float", VoxelType::Float32}};
  for (const auto& [name, type] : names) {
    const std::size_t size = type == VoxelType::UInt8 ? 1 : type == VoxelType::UInt16 ? 2 : 4;
    write(t / "t.nrrd", "NRRD0004\ntype: " + name +
                            "\ndimension: 3\nsizes: 1 1 1\nendian: little\nencoding: raw\n\n" +
                            std::string(size, '\0'));
    INFO(name);
    CHECK(loadVolume(t / "t.nrrd").type() == type);
  }
}

TEST_CASE("NRRD ushort data load in either byte order") {
  TempDir t;
  std::string little;
  std::string big;
  for (std::uint16_t v : {1, 258, 65535, 40000}) {
    little += le16(v);
    big += be16(v);
  }
  const std::string head = "NRRD0005\ntype: ushort\ndimension: 3\nsizes: 2 2 1\nencoding: raw\n";
  write(t / "le.nrrd", head + "endian: little\n\n" + little);
  write(t / "be.nrrd", head + "endian: big\n\n" + big);
  const std::vector<std::uint16_t> expected = {1, 258, 65535, 40000};
  CHECK(u16(loadVolume(t / "le.nrrd")) == expected);
  CHECK(u16(loadVolume(t / "be.nrrd")) == expected);
}

TEST_CASE("signed 16-bit NRRD data are stored plus 32768 and their file range is reported") {
  TempDir t;
  std::string data;
  for (std::int16_t v : {-1024, -1, 0, 3071}) {
    data += be16(static_cast<std::uint16_t>(v));
  }
  write(t / "ct.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 1 1\nendian: big\n"
                       "encoding: raw\n\n" +
                           data);
  const LoadedVolume loaded = loadNrrd(t / "ct.nrrd");
  CHECK(u16(loaded.volume) == std::vector<std::uint16_t>{31744, 32767, 32768, 35839});
  CHECK(loaded.info.fileValueType == "int16");
  CHECK(loaded.info.valueOffset == -32768.0);
  CHECK(loaded.info.minValue == -1024.0);
  CHECK(loaded.info.maxValue == 3071.0);
}

TEST_CASE("signed 8-bit NRRD data are stored plus 128") {
  TempDir t;
  write(t / "s8.nrrd", "NRRD0004\ntype: signed char\ndimension: 3\nsizes: 3 1 1\nencoding: raw\n\n"
                       "\x80\xff\x7f");
  const LoadedVolume loaded = loadNrrd(t / "s8.nrrd");
  CHECK(u8(loaded.volume) == std::vector<std::uint8_t>{0, 127, 255});
  CHECK(loaded.info.valueOffset == -128.0);
  CHECK(loaded.info.minValue == -128.0);
  CHECK(loaded.info.maxValue == 127.0);
}

TEST_CASE("NRRD float data load bit for bit in either byte order") {
  TempDir t;
  const std::vector<float> values = {0.0f, -1.5f, 3.25e-7f, 1e30f};
  std::string little;
  std::string big;
  for (float v : values) {
    little += le32(v);
    big += be32(v);
  }
  const std::string head = "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 2 2\nencoding: raw\n";
  write(t / "le.nrrd", head + "endian: little\n\n" + little);
  write(t / "be.nrrd", head + "endian: big\n\n" + big);
  CHECK(f32(loadVolume(t / "le.nrrd")) == values);
  const LoadedVolume loaded = loadNrrd(t / "be.nrrd");
  CHECK(f32(loaded.volume) == values);
  CHECK(loaded.info.minValue == -1.5);
  CHECK(loaded.info.maxValue == Approx(1e30));
}

TEST_CASE("gzip-encoded NRRD data decompress, under either spelling") {
  TempDir t;
  for (const std::string encoding : {"gzip", "gz"}) {
    write(t / "g.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 2\nencoding: " + encoding +
                            "\n\n" + deflateBytes(bytes12(), true));
    CHECK(u8(loadVolume(t / "g.nrrd")) == expected12());
  }
}

TEST_CASE("gzip NRRD data may be split into concatenated gzip members") {
  TempDir t;
  const std::string all = bytes12();
  write(t / "two.nrrd", kNrrd12.substr(0, kNrrd12.find("encoding")) + "encoding: gzip\n\n" +
                            deflateBytes(all.substr(0, 5), true) +
                            deflateBytes(all.substr(5), true));
  CHECK(u8(loadVolume(t / "two.nrrd")) == expected12());
}

TEST_CASE("NRRD byte skip skips leading bytes, of the decompressed data for gzip") {
  TempDir t;
  write(t / "skip.nrrd", kNrrd12 + "byte skip: 3\n\nXYZ" + bytes12());
  CHECK(u8(loadVolume(t / "skip.nrrd")) == expected12());
  write(t / "gskip.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 2\nencoding: gzip\n"
                          "byteskip: 4\n\n" +
                              deflateBytes("ABCD" + bytes12(), true));
  CHECK(u8(loadVolume(t / "gskip.nrrd")) == expected12());
}

TEST_CASE("NRRD byte skip -1 takes the data from the end of a raw file") {
  TempDir t;
  write(t / "d.raw", std::string(100, '\x01') + bytes12());
  write(t / "d.nhdr", kNrrd12 + "byte skip: -1\ndata file: d.raw\n");
  CHECK(u8(loadVolume(t / "d.nhdr")) == expected12());
}

TEST_CASE("NRRD line skip skips text lines before the data") {
  TempDir t;
  write(t / "l.raw", "first line\nsecond\n" + bytes12());
  write(t / "l.nhdr", kNrrd12 + "line skip: 2\ndata file: l.raw\n");
  CHECK(u8(loadVolume(t / "l.nhdr")) == expected12());
}

TEST_CASE("a detached NRRD header reads its one data file beside it or by absolute path") {
  TempDir t;
  fs::create_directories(t / "data");
  write(t / "data" / "v.raw", bytes12());
  write(t / "rel.nhdr", kNrrd12 + "data file: ./data/v.raw\n");
  CHECK(u8(loadVolume(t / "rel.nhdr")) == expected12());
  write(t / "abs.nhdr", kNrrd12 + "datafile: " + (t / "data" / "v.raw").string() + "\n");
  CHECK(u8(loadVolume(t / "abs.nhdr")) == expected12());
}

TEST_CASE("a NRRD data file LIST reads one slice per file by default, or slabs by subdim") {
  TempDir t;
  const std::string all = bytes12();
  writeSlices(t / "s0.raw", t / "s1.raw");
  write(t / "list.nhdr", kNrrd12 + "data file: LIST\ns0.raw\ns1.raw\n");
  CHECK(u8(loadVolume(t / "list.nhdr")) == expected12());
  // subdim 1: each file one row of 2 values, 6 files.
  std::string names;
  for (int r = 0; r < 6; ++r) {
    const std::string name = fmt::format("r{}", r); // (GCC 12 misreads "r" + to_string)
    write(t / name, all.substr(static_cast<std::size_t>(2 * r), 2));
    names += name + "\n";
  }
  write(t / "rows.nhdr", kNrrd12 + "data file: LIST 1\n" + names);
  CHECK(u8(loadVolume(t / "rows.nhdr")) == expected12());
}

TEST_CASE("a NRRD printf-style data file pattern expands to its numbered files") {
  TempDir t;
  const std::string all = bytes12();
  writeSlices(t / "slice007.raw", t / "slice009.raw");
  write(t / "p.nhdr", kNrrd12 + "data file: slice%03d.raw 7 9 2\n");
  CHECK(u8(loadVolume(t / "p.nhdr")) == expected12());
  // Descending indices, an explicit subdim of 2, gzip per file, and %% for a literal '%'.
  write(t / "x%2.gz", deflateBytes(all.substr(0, 6), true));
  write(t / "x%1.gz", deflateBytes(all.substr(6), true));
  write(t / "q.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 2\nencoding: gzip\n"
                      "data file: x%%%d.gz 2 1 -1 2\n");
  CHECK(u8(loadVolume(t / "q.nhdr")) == expected12());
}

TEST_CASE("NRRD spacing comes from the lengths of the space directions, in space units") {
  TempDir t;
  write(t / "d.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nspace: right-anterior-superior\n"
                      "sizes: 2 3 2\nspace directions: (3,4,0) (0, 0.5, 0) (0,0,-2)\n"
                      "space units: \"cm\" \"cm\" \"cm\"\nspace origin: (0,0,0)\n"
                      "encoding: raw\n\n" +
                          bytes12());
  const VolumeData v = loadVolume(t / "d.nrrd");
  CHECK(v.spacingMm.x == Approx(50.0));
  CHECK(v.spacingMm.y == Approx(5.0));
  CHECK(v.spacingMm.z == Approx(20.0));
}

TEST_CASE("NRRD spacings take their units, a negative spacing its magnitude, nan means 1 mm") {
  TempDir t;
  write(t / "u.nrrd",
        kNrrd12 + "spacings: -0.002 nan 0.5\nunits: \"m\" \"mm\" \"um\"\n\n" + bytes12());
  const VolumeData v = loadVolume(t / "u.nrrd");
  CHECK(v.spacingMm.x == Approx(2.0));
  CHECK(v.spacingMm.y == 1.0);
  CHECK(v.spacingMm.z == Approx(0.0005));
}

TEST_CASE("a NRRD export round-trips through the loader for every voxel type") {
  TempDir t;
  VolumeData v;
  v.dims = {3, 2, 2};
  v.spacingMm = {0.125, 2.5, 1.0 / 3.0};
  SECTION("uint8") {
    v.voxels = std::vector<std::uint8_t>{0, 1, 2, 3, 250, 251, 252, 253, 254, 255, 7, 9};
  }
  SECTION("uint16") {
    v.voxels = std::vector<std::uint16_t>{0, 1, 256, 65535, 2, 3, 4, 5, 6, 7, 8, 9};
  }
  SECTION("float") {
    v.voxels = std::vector<float>{0.f, 0.1f, -2.f, 1e-30f, 5.f, 6.f, 7.f, 8.f, 9.f, 1.f, 2.f, 3.f};
  }
  writeNrrd(t / "v.nrrd", v);
  const VolumeData back = loadVolume(t / "v.nrrd");
  CHECK(back.dims == v.dims);
  CHECK(back.spacingMm == v.spacingMm);
  CHECK(back.voxels == v.voxels);
}

// ------------------------------------------------------------------------------------ MetaImage

TEST_CASE("a MetaImage .mhd reads its detached big-endian ushort data") {
  TempDir t;
  std::string data;
  for (std::uint16_t v = 0; v < 12; ++v) {
    data += be16(static_cast<std::uint16_t>(v * 5000 + 3));
  }
  write(t / "m.raw", data);
  write(t / "m.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 3 2\n"
                     "ElementSpacing = 0.7 0.8 1.9\nElementType = MET_USHORT\n"
                     "BinaryData = True\nBinaryDataByteOrderMSB = True\nElementDataFile = m.raw\n");
  const LoadedVolume loaded = loadMetaImage(t / "m.mhd");
  CHECK(loaded.volume.dims == glm::u32vec3(2, 3, 2));
  CHECK(loaded.volume.spacingMm == glm::dvec3(0.7, 0.8, 1.9));
  std::vector<std::uint16_t> expected;
  for (std::uint16_t v = 0; v < 12; ++v) {
    expected.push_back(static_cast<std::uint16_t>(v * 5000 + 3));
  }
  CHECK(u16(loaded.volume) == expected);
  CHECK(loaded.info.format == "metaimage");
}

TEST_CASE("a MetaImage .mha reads LOCAL float data after its header") {
  TempDir t;
  const std::vector<float> values = {1.f, 2.f, -3.5f, 4.f};
  std::string data;
  for (float v : values) {
    data += le32(v);
  }
  write(t / "m.mha", "NDims = 3\nDimSize = 2 2 1\nElementType = MET_FLOAT\n"
                     "ElementByteOrderMSB = False\nElementDataFile = LOCAL\n" +
                         data);
  const LoadedVolume loaded = loadVolumeFile(t / "m.mha");
  CHECK(f32(loaded.volume) == values);
  CHECK(loaded.volume.spacingMm == glm::dvec3(1.0, 1.0, 1.0));
}

TEST_CASE("MetaImage MET_SHORT is offset like NRRD short, and ElementSize stands in for spacing") {
  TempDir t;
  write(t / "s.raw", le16(static_cast<std::uint16_t>(std::int16_t{-1000})) + le16(1000));
  write(t / "s.mhd", "NDims = 3\nDimSize = 2 1 1\nElementSize = 2 3 4\nElementType = MET_SHORT\n"
                     "ElementDataFile = s.raw\n");
  const LoadedVolume loaded = loadMetaImage(t / "s.mhd");
  CHECK(u16(loaded.volume) == std::vector<std::uint16_t>{31768, 33768});
  CHECK(loaded.info.minValue == -1000.0);
  CHECK(loaded.volume.spacingMm == glm::dvec3(2.0, 3.0, 4.0));
}

TEST_CASE("MetaImage zlib-compressed data and HeaderSize load") {
  TempDir t;
  write(t / "c.zraw", deflateBytes(bytes12(), false));
  write(t / "c.mhd", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\nCompressedData = True\n"
                     "CompressedDataSize = 99\nElementDataFile = c.zraw\n");
  CHECK(u8(loadVolume(t / "c.mhd")) == expected12());
  write(t / "h.raw", "HEADER--" + bytes12());
  write(t / "h.mhd", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\nHeaderSize = 8\n"
                     "ElementDataFile = h.raw\n");
  CHECK(u8(loadVolume(t / "h.mhd")) == expected12());
  write(t / "e.mhd", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\nHeaderSize = -1\n"
                     "ElementDataFile = h.raw\n");
  CHECK(u8(loadVolume(t / "e.mhd")) == expected12());
}

TEST_CASE("MetaImage LIST and pattern data files load slice by slice") {
  TempDir t;
  writeSlices(t / "a.raw", t / "b.raw");
  write(t / "l.mhd", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n"
                     "ElementDataFile = LIST 2D\na.raw\nb.raw\n");
  CHECK(u8(loadVolume(t / "l.mhd")) == expected12());
  writeSlices(t / "im01.raw", t / "im02.raw");
  write(t / "p.mhd", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n"
                     "ElementDataFile = im%02d.raw 1 2 1\n");
  CHECK(u8(loadVolume(t / "p.mhd")) == expected12());
}

// -------------------------------------------------------------------------------------- RAW+inf

TEST_CASE("a RAW + .inf export round-trips through the loader, from either file's name") {
  TempDir t;
  VolumeData v;
  v.dims = {2, 3, 2};
  v.voxels = expected12();
  writeRawInf(t / "cyl.raw", v);
  const LoadedVolume loaded = loadVolumeFile(t / "cyl.raw");
  CHECK(loaded.volume.dims == v.dims);
  CHECK(loaded.volume.spacingMm == glm::dvec3(1.0, 1.0, 1.0));
  CHECK(u8(loaded.volume) == expected12());
  CHECK(loaded.info.format == "raw+inf");
  CHECK(loaded.info.spacingNote == "spacing not stored in RAW + .inf: 1 mm assumed on every axis");
  CHECK(u8(loadVolume(t / "cyl.inf")) == expected12());
}

TEST_CASE("a hand-made .inf may spread its three dimensions over lines") {
  TempDir t;
  write(t / "h.raw", bytes12());
  write(t / "h.inf", "2\n3\n2");
  CHECK(loadVolume(t / "h.raw").dims == glm::u32vec3(2, 3, 2));
}

// ---------------------------------------------------------------------------------------- errors

TEST_CASE("a volume file of unknown extension is refused by name") {
  TempDir t;
  CHECK_THROWS_MATCHES(loadVolume(t / "v.vtk"), InputError,
                       Catch::Matchers::Message((t / "v.vtk").string() +
                                                ": unknown volume format '.vtk' (expected .nrrd, "
                                                ".nhdr, .mhd, .mha, or .raw with its .inf)"));
}

TEST_CASE("a missing header file is an IoError naming it") {
  TempDir t;
  CHECK_THROWS_MATCHES(loadVolume(t / "none.nrrd"), IoError,
                       Catch::Matchers::Message((t / "none.nrrd").string() +
                                                ": cannot open: No such file or directory"));
  CHECK_THROWS_MATCHES(loadVolume(t / "none.mhd"), IoError,
                       Catch::Matchers::Message((t / "none.mhd").string() +
                                                ": cannot open: No such file or directory"));
}

TEST_CASE("NRRD header errors name the file, the line and the field") {
  TempDir t;
  const fs::path f = t / "e.nrrd";
  const std::string n = (t / "e.nrrd").string();
  const auto fails = [&](const std::string& header, const std::string& message) {
    write(f, header);
    INFO(header);
    CHECK_THROWS_MATCHES(loadVolume(f), InputError, Catch::Matchers::Message(n + message));
  };
  fails("P5 2 3\n255\n", ":1: not a NRRD file: the first line must be NRRD0001 to NRRD0005, "
                         "found 'P5 2 3'");
  fails("NRRD0004\ntype: uchar\nthis is not a field\n",
        ":3: malformed header line 'this is not a field' (expected 'field: value')");
  fails("NRRD0004\ntype: uchar\ntype: float\n", ":3: field 'type' given twice (first on line 2)");
  fails("NRRD0004\ntype: uchar\nsizes: 2 3 2\nencoding: raw\n\n",
        ": required field 'dimension' is missing");
  fails("NRRD0004\ndimension: 2\n", ":2: field 'dimension': depthcue loads 3D volumes; "
                                    "dimension '2' is not supported");
  fails("NRRD0004\ndimension: 3\ntype: int\n",
        ":3: field 'type': type 'int' is not supported: depthcue loads 8- and 16-bit integers "
        "and float");
  fails("NRRD0004\ndimension: 3\ntype: double\n",
        ":3: field 'type': type 'double' is not supported: depthcue loads 8- and 16-bit "
        "integers and float");
  fails("NRRD0004\ndimension: 3\ntype: quux\n", ":3: field 'type': unknown type 'quux'");
  fails("NRRD0004\ndimension: 3\ntype: uchar\n", ": required field 'sizes' is missing");
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 2 3\n",
        ":4: field 'sizes': expected 3 sizes, found 2");
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 2 0 2\n",
        ":4: field 'sizes': size '0' is not a positive integer below 2^32");
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 2 -3 2\n",
        ":4: field 'sizes': size '-3' is not a positive integer below 2^32");
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 2 x 2\n",
        ":4: field 'sizes': size 'x' is not a positive integer below 2^32");
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 4294967296 1 1\n",
        ":4: field 'sizes': size '4294967296' is not a positive integer below 2^32");
  // Each size fits 32 bits but their product would overflow them (and exceed the limit).
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 4294967295 4294967295 4294967295\n",
        ":4: field 'sizes': 4294967295 x 4294967295 x 4294967295 voxels is more than the "
        "17179869184 a volume may have");
  // 2^17 x 2^17 x 2^30 is 2^64: a product taken in 64 bits wraps to 0 voxels.
  fails("NRRD0004\ndimension: 3\ntype: uchar\nsizes: 131072 131072 1073741824\n",
        ":4: field 'sizes': 131072 x 131072 x 1073741824 voxels is more than the 17179869184 a "
        "volume may have");
  fails(kNrrd12.substr(0, kNrrd12.find("encoding")), ": required field 'encoding' is missing");
  fails(kNrrd12.substr(0, kNrrd12.find("encoding")) + "encoding: ascii\n",
        ":5: field 'encoding': encoding 'ascii' is not supported (raw, gzip)");
  fails("NRRD0004\ntype: short\ndimension: 3\nsizes: 2 3 2\nencoding: raw\n\n",
        ": required field 'endian' is missing (the data are int16)");
  fails("NRRD0004\ntype: short\ndimension: 3\nsizes: 2 3 2\nencoding: raw\nendian: middle\n\n",
        ":6: field 'endian': 'middle' is neither little nor big");
  fails(kNrrd12 + "spacings: 1 1\n", ":6: field 'spacings': expected 3 spacings, found 2");
  fails(kNrrd12 + "spacings: 1 0 1\n",
        ":6: field 'spacings': spacing 0 is not a finite non-zero number");
  fails(kNrrd12 + "spacings: 1 one 1\n", ":6: field 'spacings': 'one' is not a number");
  fails(kNrrd12 + "spacings: 1 1 1\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n",
        ":6: field 'spacings': fields 'spacings' and 'space directions' (line 7) exclude each "
        "other");
  fails(kNrrd12 + "space directions: (1,0,0) (0,1,0)\n",
        ":6: field 'space directions': expected three vectors like (1,0,0), found '(1,0,0) "
        "(0,1,0)'");
  fails(kNrrd12 + "space directions: (1,0,0) (0,a,0) (0,0,1)\n",
        ":6: field 'space directions': expected three vectors like (1,0,0), found '(1,0,0) "
        "(0,a,0) (0,0,1)'");
  fails(kNrrd12 + "spacings: 1 1 1\nunits: \"mm\" \"furlong\" \"mm\"\n",
        ":7: field 'units': unit 'furlong' is not one of mm, cm, m, um");
  fails(kNrrd12 + "spacings: 1 1 1\nunits: mm mm mm\n",
        ":7: field 'units': units must be quoted, as in \"mm\" \"mm\" \"mm\"");
  fails(kNrrd12 + "byte skip: -2\n", ":6: field 'byte skip': '-2' is not an integer of at "
                                     "least -1");
  fails("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 2\nencoding: gzip\nbyte skip: -1\n",
        ":6: field 'byte skip': -1 (data at the end) needs raw encoding");
  fails(kNrrd12 + "line skip: x\n", ":6: field 'line skip': 'x' is not a non-negative integer");
}

TEST_CASE("NRRD data file errors name the header line and the data file") {
  TempDir t;
  const std::string n = (t / "d.nhdr").string();
  const auto fails = [&](const std::string& header, const std::string& message) {
    write(t / "d.nhdr", header);
    INFO(header);
    CHECK_THROWS_MATCHES(loadVolume(t / "d.nhdr"), InputError,
                         Catch::Matchers::Message(n + message));
  };
  fails(kNrrd12, ": required field 'data file' is missing: a detached header (.nhdr) names "
                 "its data file");
  fails(kNrrd12 + "data file: gone.raw\n",
        ":6: data file 'gone.raw': cannot open: No such file or directory");
  write(t / "s1.raw", std::string(6, '\0'));
  fails(kNrrd12 + "data file: LIST\ns1.raw\n",
        ":6: field 'data file': 1 files named, but sizes 2 3 2 with 2 dimensions per file need "
        "2");
  fails(kNrrd12 + "data file: LIST\ns1.raw\ns2.raw\n",
        ":8: data file 's2.raw': cannot open: No such file or directory");
  fails(kNrrd12 + "data file: LIST 4\n",
        ":6: field 'data file': subdimension '4' is not between 1 and 3");
  // Only the data file field starts a list: another field whose name begins with "data" and
  // whose value is LIST does not turn the header's next lines into file names.
  fails(kNrrd12 + "datatype: LIST\ns1.raw\n",
        ":7: malformed header line 's1.raw' (expected 'field: value')");
  fails(kNrrd12 + "data file: s%d.raw 1 2 1\n",
        ":6: data file 's2.raw': cannot open: No such file or directory");
  fails(kNrrd12 + "data file: s%s.raw 1 2 1\n",
        ":6: field 'data file': file name pattern 's%s.raw' must hold exactly one integer "
        "conversion such as %d or %03d");
  fails(kNrrd12 + "data file: s%d%d.raw 1 2 1\n",
        ":6: field 'data file': file name pattern 's%d%d.raw' must hold exactly one integer "
        "conversion such as %d or %03d");
  fails(kNrrd12 + "data file: s%d.raw 1 2 0\n",
        ":6: field 'data file': indices 1 to 2 in steps of 0 name no file");
  fails(kNrrd12 + "data file: s%d.raw 2 1 1\n",
        ":6: field 'data file': indices 2 to 1 in steps of 1 name no file");
  fails(kNrrd12 + "data file: s%d.raw 1 b 1\n", ":6: field 'data file': 'b' is not an integer");
  fails(kNrrd12 + "data file: s%d.raw 1 3 1\n",
        ":6: field 'data file': 3 files named, but sizes 2 3 2 with 2 dimensions per file need "
        "2");
  // A slice file one byte short.
  write(t / "s2.raw", std::string(5, '\0'));
  fails(kNrrd12 + "data file: s%d.raw 1 2 1\n",
        ":6: data file 's2.raw': data truncated: 5 bytes of data where 6 uint8 values need 6 "
        "bytes");
  write(t / "v.raw", bytes12());
  fails(kNrrd12 + "byte skip: 4\ndata file: v.raw\n",
        ":7: data file 'v.raw': data truncated: 8 bytes of data after skipping 4 where 12 uint8 "
        "values need 12 bytes");
  fails(kNrrd12 + "byte skip: 40\ndata file: v.raw\n",
        ":7: data file 'v.raw': data truncated: 0 bytes of data after skipping 40 where 12 "
        "uint8 values need 12 bytes");
  fails(kNrrd12 + "line skip: 1\ndata file: v.raw\n",
        ":7: data file 'v.raw': data truncated: the file ends before the 1 lines to skip");
  // Far more voxels than the file holds: refused from the file size, before any allocation.
  fails("NRRD0004\ntype: float\ndimension: 3\nsizes: 2048 2048 2048\nendian: little\n"
        "encoding: raw\nbyte skip: -1\ndata file: v.raw\n",
        ":8: data file 'v.raw': data truncated: 12 bytes of data where 8589934592 float values "
        "need 34359738368 bytes");
}

TEST_CASE("truncated or corrupt attached NRRD data are refused by name") {
  TempDir t;
  const fs::path f = t / "a.nrrd";
  const std::string n = (t / "a.nrrd").string();
  write(f, kNrrd12 + "\n" + bytes12().substr(0, 11));
  CHECK_THROWS_MATCHES(loadVolume(f), InputError,
                       Catch::Matchers::Message(n + ": data truncated: 11 bytes of data where 12 "
                                                    "uint8 values need 12 bytes"));
  write(f, kNrrd12); // the header never ends
  CHECK_THROWS_MATCHES(loadVolume(f), InputError,
                       Catch::Matchers::Message(n + ": data truncated: 0 bytes of data where 12 "
                                                    "uint8 values need 12 bytes"));
  const std::string gz = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 2\nencoding: gzip\n\n";
  const std::string stream = deflateBytes(bytes12(), true);
  write(f, gz + stream.substr(0, 10)); // the gzip member header alone
  CHECK_THROWS_WITH(loadVolume(f), n + ": compressed data truncated: they decompress to 0 bytes "
                                       "where 12 uint8 values need 12 bytes");
  write(f, gz + deflateBytes(bytes12().substr(0, 7), true));
  CHECK_THROWS_WITH(loadVolume(f), n + ": compressed data truncated: they decompress to 7 bytes "
                                       "where 12 uint8 values need 12 bytes");
  write(f, gz + "this is not gzip at all");
  CHECK_THROWS_WITH(loadVolume(f), Contains(n + ": compressed data corrupt: "));
  write(f, gz);
  CHECK_THROWS_WITH(loadVolume(f), n + ": compressed data truncated: 0 bytes cannot hold what 12 "
                                       "uint8 values need 12 bytes");
  // A 2048^3 float volume claimed by a few dozen compressed bytes: refused before inflating.
  write(f, "NRRD0004\ntype: float\ndimension: 3\nsizes: 2048 2048 2048\nendian: little\n"
           "encoding: gzip\n\n" +
               stream);
  CHECK_THROWS_WITH(loadVolume(f),
                    n + ": compressed data truncated: " + std::to_string(stream.size()) +
                        " bytes cannot hold what 8589934592 float values need "
                        "34359738368 bytes");
}

TEST_CASE("MetaImage header errors name the file, the line and the key") {
  TempDir t;
  const std::string n = (t / "m.mhd").string();
  const auto fails = [&](const std::string& header, const std::string& message) {
    write(t / "m.mhd", header);
    INFO(header);
    CHECK_THROWS_MATCHES(loadVolume(t / "m.mhd"), InputError,
                         Catch::Matchers::Message(n + message));
  };
  const std::string ok = "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n";
  fails("NDims = 3\nDimSize 2 3 2\n",
        ":2: malformed header line 'DimSize 2 3 2' (expected 'Key = Value')");
  fails("NDims = 3\nNDims = 3\n", ":2: 'NDims' given twice (first on line 1)");
  fails(ok, ": required 'ElementDataFile' is missing (it ends the header)");
  fails("DimSize = 2 3 2\nElementType = MET_UCHAR\nElementDataFile = x.raw\n",
        ": required 'NDims' is missing");
  fails("ObjectType = Mesh\nNDims = 3\nElementDataFile = x.raw\n",
        ":1: 'ObjectType': 'Mesh' is not an Image");
  fails("NDims = 2\nElementDataFile = x.raw\n",
        ":1: 'NDims': depthcue loads 3D volumes; '2' is not supported");
  fails(ok + "ElementNumberOfChannels = 3\nElementDataFile = x.raw\n",
        ":4: 'ElementNumberOfChannels': depthcue loads one value per voxel, not '3'");
  fails(ok + "BinaryData = False\nElementDataFile = x.raw\n",
        ": 'BinaryData = False' (text data) is not supported");
  fails(ok + "BinaryData = Maybe\nElementDataFile = x.raw\n",
        ":4: 'BinaryData': 'Maybe' is neither True nor False");
  fails("NDims = 3\nDimSize = 2 3 2\nElementType = MET_DOUBLE\nElementDataFile = x.raw\n",
        ":3: 'ElementType': 'MET_DOUBLE' is not supported: depthcue loads MET_CHAR, MET_UCHAR, "
        "MET_SHORT, MET_USHORT and MET_FLOAT");
  fails("NDims = 3\nDimSize = 2 3 2\nElementType = uchar\nElementDataFile = x.raw\n",
        ":3: 'ElementType': unknown element type 'uchar'");
  fails("NDims = 3\nDimSize = 2 3 0\nElementType = MET_UCHAR\nElementDataFile = x.raw\n",
        ":2: 'DimSize': size '0' is not a positive integer below 2^32");
  fails(ok + "ElementSpacing = 1 -1 1\nElementDataFile = x.raw\n",
        ":4: 'ElementSpacing': '-1' is not a positive number");
  fails(ok + "HeaderSize = -5\nElementDataFile = x.raw\n",
        ":4: 'HeaderSize': '-5' is not an integer of at least -1");
  fails(ok + "CompressedData = True\nHeaderSize = -1\nElementDataFile = x.raw\n",
        ":5: 'HeaderSize': -1 (data at the end) needs uncompressed data");
  fails(ok + "ElementDataFile = x.raw\n",
        ":4: data file 'x.raw': cannot open: No such file or directory");
  fails(ok + "ElementDataFile = LIST 5D\n",
        ":4: 'ElementDataFile': dimensions per file '5' are not between 1 and 3");
  fails(ok + "ElementDataFile = LIST\na.raw\n",
        ":4: 'ElementDataFile': 1 files named, but DimSize 2 3 2 with 2 dimensions per file "
        "needs 2");
  write(t / "short.raw", std::string(11, '\0'));
  fails(ok + "ElementDataFile = short.raw\n",
        ":4: data file 'short.raw': data truncated: 11 bytes of data where 12 uint8 values "
        "need 12 bytes");
  write(t / "m.mhd", ok + "CompressedData = True\nElementDataFile = short.raw\n");
  CHECK_THROWS_WITH(loadVolume(t / "m.mhd"),
                    Contains(n + ":5: data file 'short.raw': compressed data corrupt: "));
}

// A deliberate change: header numbers are read by core's parseDouble, which refuses inf and
// nan (the loaders' own parser took them). nan stays the word NRRD writes for an unknown
// spacing (see "NRRD spacings take their units...").
TEST_CASE("inf and nan header values are refused with a one-line message naming the field") {
  TempDir t;
  const auto refused = [&](const std::string& file, const std::string& header, int line,
                           const std::string& field, const std::string& message) {
    write(t / file, header);
    INFO(header);
    try {
      loadVolume(t / file);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()) ==
            (t / file).string() + ":" + std::to_string(line) + ": " + field + ": " + message);
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
      REQUIRE(e.location().has_value());
      CHECK(e.location()->line == line);
      CHECK(e.location()->field == field);
    }
  };
  refused("i.nrrd", kNrrd12 + "spacings: 1 inf 1\n", 6, "field 'spacings'",
          "'inf' is not a number");
  refused("i.nrrd", kNrrd12 + "spacings: -inf 1 1\n", 6, "field 'spacings'",
          "'-inf' is not a number");
  refused("i.nrrd", kNrrd12 + "space directions: (1,0,0) (0,nan,0) (0,0,1)\n", 6,
          "field 'space directions'",
          "expected three vectors like (1,0,0), found '(1,0,0) (0,nan,0) (0,0,1)'");
  const std::string meta = "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n";
  refused("i.mhd", meta + "ElementSpacing = 1 inf 1\nElementDataFile = x.raw\n", 4,
          "'ElementSpacing'", "'inf' is not a positive number");
  refused("i.mhd", meta + "ElementSpacing = nan 1 1\nElementDataFile = x.raw\n", 4,
          "'ElementSpacing'", "'nan' is not a positive number");
}

TEST_CASE("a truncated .mha LOCAL volume is refused by name") {
  TempDir t;
  write(t / "m.mha", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_USHORT\n"
                     "ElementDataFile = LOCAL\n" +
                         std::string(23, '\0'));
  CHECK_THROWS_MATCHES(loadVolume(t / "m.mha"), InputError,
                       Catch::Matchers::Message((t / "m.mha").string() +
                                                ": data truncated: 23 bytes of data where 12 "
                                                "uint16 values need 24 bytes"));
}

TEST_CASE("RAW + .inf errors name the file that is wrong") {
  TempDir t;
  write(t / "v.raw", bytes12());
  CHECK_THROWS_MATCHES(
      loadVolume(t / "v.raw"), InputError,
      Catch::Matchers::Message((t / "v.raw").string() + ": cannot open its dimensions file " +
                               (t / "v.inf").string() + ": No such file or directory"));
  const auto fails = [&](const std::string& inf, const std::string& message) {
    write(t / "v.inf", inf);
    INFO(inf);
    CHECK_THROWS_MATCHES(loadVolume(t / "v.raw"), InputError, Catch::Matchers::Message(message));
  };
  fails("2 3\n", (t / "v.inf").string() + ": expected three dimensions 'nx ny nz', found 2 words");
  fails("2 3 2 1\n",
        (t / "v.inf").string() + ": expected three dimensions 'nx ny nz', found 4 words");
  fails("2\n3\nzwei\n", (t / "v.inf").string() + ":3: dimension 'zwei' is not a positive integer");
  fails("2 0 2\n", (t / "v.inf").string() + ":1: dimension '0' is not a positive integer");
  fails("3000000 3000000 3000000\n",
        (t / "v.inf").string() +
            ": 3000000 x 3000000 x 3000000 voxels is more than the 17179869184 a "
            "volume may have");
  fails(std::string(5000, ' '),
        (t / "v.inf").string() + ": not a dimensions file: longer than 4096 bytes");
  fails("2 3 1\n", (t / "v.raw").string() +
                       ": holds 12 bytes, but v.inf's dimensions 2 3 1 need 6 (the "
                       "format holds one unsigned byte per voxel)");
  fails("2 3 3\n", (t / "v.raw").string() +
                       ": data truncated: 12 bytes of data where 18 uint8 values "
                       "need 18 bytes");
}

TEST_CASE("every truncation and every flipped byte of a volume file loads or throws InputError") {
  // Run under AddressSanitizer this also shows that no prefix or corruption reads out of bounds.
  TempDir t;
  const std::string gzipNrrd = "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 3 2\n"
                               "endian: little\nencoding: gzip\n\n" +
                               deflateBytes(bytes12() + bytes12(), true);
  const std::string rawNrrd = kNrrd12 + "\n" + bytes12();
  const std::string mha = "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n"
                          "ElementDataFile = LOCAL\n" +
                          bytes12();
  for (const auto& [name, full] :
       {std::pair{std::string("g.nrrd"), gzipNrrd}, std::pair{std::string("r.nrrd"), rawNrrd},
        std::pair{std::string("l.mha"), mha}}) {
    const fs::path f = t / name;
    int loaded = 0;
    for (std::size_t length = 0; length < full.size(); ++length) {
      write(f, full.substr(0, length));
      INFO(name << " cut to " << length << " bytes");
      CHECK_THROWS_AS(loadVolume(f), InputError);
    }
    for (std::size_t at = 0; at < full.size(); ++at) {
      std::string bad = full;
      bad[at] = static_cast<char>(bad[at] ^ 0x5A);
      write(f, bad);
      INFO(name << " with byte " << at << " flipped");
      try {
        const VolumeData v = loadVolume(f);
        CHECK(v.voxelCount() * (v.type() == VoxelType::UInt16 ? 2u : 1u) <= full.size() * 64);
        ++loaded;
      } catch (const InputError&) {
        // refused: fine
      }
    }
    write(f, full);
    CHECK(loadVolume(f).dims == glm::u32vec3(2, 3, 2));
    CHECK(loaded < static_cast<int>(full.size()));
  }
}

TEST_CASE("volumes named by a relative path load, attached and detached data alike") {
  TempDir t;
  write(t / "a.nrrd", kNrrd12 + "\n" + bytes12());
  write(t / "v.raw", bytes12());
  write(t / "d.nhdr", kNrrd12 + "data file: v.raw\n");
  write(t / "l.mha", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n"
                     "ElementDataFile = LOCAL\n" +
                         bytes12());
  write(t / "m.mhd", "NDims = 3\nDimSize = 2 3 2\nElementType = MET_UCHAR\n"
                     "ElementDataFile = v.raw\n");
  const fs::path relative = fs::relative(t.path());
  REQUIRE(relative.is_relative());
  for (const char* name : {"a.nrrd", "d.nhdr", "l.mha", "m.mhd"}) {
    INFO(name);
    CHECK(u8(loadVolume(relative / name)) == expected12());
  }
}
