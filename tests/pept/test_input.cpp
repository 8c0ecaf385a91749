// Reading PEPT inputs: the ADAC Forte text format (header, units, camera frame), the 7-column
// LoR CSV, located-position CSV, the HDF5 groups pept-process writes; and each bad input's
// message naming file, place and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sfb/core/error.hpp"
#include "sfb/pept/input.hpp"
#include "sfb/pept/pept_output.hpp"
#include "sfb/pept/pept_text.hpp"
#include "sfb/pept/threads.hpp"
#include "sfb/schema/output.hpp"

using namespace sfb::pept;
namespace fs = std::filesystem;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "sfb_pept_input";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

const char* kAdacHeader =
    "University of Birmingham Positron Imaging Centre\n"
    "Columns are formatted as [t, x1, y1, x2, y2]\n\n"
    "Separation=   600\n"
    "f(opt) :  0.050      Displacement parameters :    300,   400,  1500\n"
    "Fixed slices:    250 events/slice,    1 locations/slice\n\n";

// The message of the InputError `f` throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const sfb::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PeptInput, AdacHeaderAndRows) {
  const std::string path = write_file("adac.txt", std::string(kAdacHeader) +
                                                      "  0.0\t190.0\t168.7\t346.3\t142.8\n"
                                                      "  0.1\t243.7\t167.6\t314.5\t313.9\n");
  const PeptInput in = read_input(path, {});
  ASSERT_TRUE(in.lors.has_value());
  const LorRecording& r = *in.lors;
  EXPECT_EQ(r.format, "adac");
  EXPECT_EQ(*r.adac.separation_mm, 600);
  EXPECT_EQ(*r.adac.f_opt, 0.05);
  EXPECT_EQ(*r.adac.events_per_slice, 250u);
  ASSERT_EQ(r.lors.size(), 2u);
  EXPECT_NEAR(r.lors.time[1], 1e-4, 1e-15);
  // auto axes for ADAC = xzy: camera (x, y, z) -> lab (x, z, y); screen 2 at camera z = 0.6 m.
  EXPECT_NEAR(r.lors.start[0][0], 0.190, 1e-12);
  EXPECT_NEAR(r.lors.start[0][1], 0.0, 1e-12);
  EXPECT_NEAR(r.lors.start[0][2], 0.1687, 1e-12);
  EXPECT_NEAR(r.lors.end[0][1], 0.6, 1e-12);
  EXPECT_NEAR(r.lors.end[0][2], 0.1428, 1e-12);
}

TEST(PeptInput, AxesOffsetAndSeparationOptions) {
  const std::string path =
      write_file("adac2.txt", std::string(kAdacHeader) + "5\t100\t200\t300\t400\n");
  InputOptions o;
  o.lor.axes = "x-zy";
  o.lor.offset = {1, 2, 3};
  o.lor.separation = 0.5;
  const LorRecording r = *read_input(path, o).lors;
  EXPECT_NEAR(r.lors.start[0][2], 3 - 0.2, 1e-12);  // camera y = 0.2 m, flipped, + 3
  EXPECT_NEAR(r.lors.end[0][1], 2 + 0.5, 1e-12);    // separation option wins over the header
}

TEST(PeptInput, MissingSeparationIsNamed) {
  const std::string path =
      write_file("nosep.txt", "f(opt) :  0.050\nFixed slices: 250 events/slice\n0\t1\t2\t3\t4\n");
  const std::string msg = error_of([&] { read_input(path, {}); });
  EXPECT_NE(msg.find("nosep.txt: header: expected a 'Separation= <mm>' line"), std::string::npos)
      << msg;
  InputOptions o;
  o.lor.separation = 0.6;
  EXPECT_NO_THROW(read_input(path, o));
}

TEST(PeptInput, LorCsvWithUnits) {
  const std::string path = write_file("lors.csv",
                                      "t,x1,y1,z1,x2,y2,z2\n"
                                      "1.5,10,20,0,30,40,600\n"
                                      "2.5,11,21,0,31,41,600\n");
  InputOptions o;
  o.lor.time_unit = "ms";
  o.lor.length_unit = "mm";
  const LorRecording r = *read_input(path, o).lors;
  EXPECT_EQ(r.format, "lors-csv");
  EXPECT_NEAR(r.lors.time[0], 1.5e-3, 1e-15);
  EXPECT_NEAR(r.lors.end[1][2], 0.6, 1e-12);  // CSV axes default: as written (xyz)
}

TEST(PeptInput, PositionsCsvFourAndFiveColumns) {
  const Track four =
      *read_input(write_file("p4.csv", "0,0.1,0.2,0.3\n0.01,0.1,0.2,0.31\n"), {}).track;
  EXPECT_EQ(four.size(), 2u);
  EXPECT_TRUE(four.error.empty());
  const Track five = *read_input(write_file("p5.csv", "# t x y z e\n0 1 2 3 0.5\n10 1 2 4 0.25\n"),
                                 [] {
                                   InputOptions o;
                                   o.lor.time_unit = "ms";
                                   o.lor.length_unit = "cm";
                                   return o;
                                 }())
                          .track;
  EXPECT_NEAR(five.time[1], 0.01, 1e-15);
  EXPECT_NEAR(five.position[1][2], 0.04, 1e-15);
  EXPECT_NEAR(five.error[1][1], 0.0025, 1e-15);
}

TEST(PeptInput, BadInputsNameFileAndPlace) {
  auto msg = [](const std::string& name, const std::string& text) {
    return error_of([&] { read_input(write_file(name, text), {}); });
  };
  EXPECT_NE(msg("empty.csv", "").find("empty.csv: expected a table of numbers"), std::string::npos);
  EXPECT_NE(msg("six.csv", "0,1,2,3,4,5\n").find("six.csv: line 1: expected positions"),
            std::string::npos);
  EXPECT_NE(msg("ragged.csv", "0,1,2,3\n1,2,3\n").find("ragged.csv: line 2: expected 4 columns"),
            std::string::npos);
  EXPECT_NE(msg("unsorted.csv", "0,1,2,3\n0.2,1,2,3\n0.1,1,2,3\n")
                .find("unsorted.csv: line 3: expected increasing times"),
            std::string::npos);
  EXPECT_NE(msg("unsorted_lors.csv", "1,0,0,0,1,1,1\n0,0,0,0,1,1,1\n")
                .find("unsorted_lors.csv: line 2: expected non-decreasing times"),
            std::string::npos);
  EXPECT_NE(msg("point.csv", "0,1,1,1,1,1,1\n").find("point.csv: line 1: expected the two ends"),
            std::string::npos);
  EXPECT_NE(msg("adac_cols.txt", std::string(kAdacHeader) + "0 1 2 3\n")
                .find("adac_cols.txt: line 8: expected 5 columns t x1 y1 x2 y2"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_input("/no/such/file.csv", {}); }).find("cannot open"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_input("x.h5", {}); }).find("name the group inside the file"),
            std::string::npos);
}

// What pept-process writes as `located` reads back as a track.
TEST(PeptInput, LocatedGroupRoundTrip) {
  const std::string path = write_file("located.h5", "");  // creates the folder; replaced below
  LocateResult r;
  for (int i = 0; i < 3; ++i) {
    Location l;
    l.time = 0.01 * i;
    l.position = {0.1 * i, 0.2, 0.3};
    l.error = {1e-3, 2e-3, 3e-3};
    l.lines_used = 75;
    r.locations.push_back(l);
  }
  {
    sfb::schema::OutputFile out(path, true, {"test", "test", {}, std::nullopt});
    write_located(out.group("measurements/pept"), r, {}, {"lors.csv", "lors-csv", "", 750});
    out.commit();
  }
  const Track t = *read_input(path + ":/measurements/pept/located", {}).track;
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.position[2], (Vec3{0.2, 0.2, 0.3}));
  EXPECT_EQ(t.error[1], (Vec3{1e-3, 2e-3, 3e-3}));
}

// A slice count no real header has (found by tests/fuzz/fuzz_pept under UBSan: its conversion
// to size_t was undefined) is not taken.
TEST(PeptInput, AdacHeaderIgnoresAnImpossibleSliceCount) {
  EXPECT_EQ(parse_adac_header("Fixed slices:    250 events/slice\n").events_per_slice, 250u);
  for (const char* count : {"1e300", "inf", "1e16"})
    EXPECT_FALSE(parse_adac_header(std::string("Fixed slices: ") + count + " events/slice\n")
                     .events_per_slice)
        << count;
}

// Rows parsed in stretches on two threads (stretches of 64 bytes here) give the table of one
// pass, and the first bad line of the file wins whichever stretch holds it.
TEST(PeptInput, StretchesOnThreadsGiveTheTableOfOnePass) {
  std::string text = kAdacHeader;
  for (int i = 0; i < 400; ++i) {
    text +=
        std::to_string(i) + " " + std::to_string(i * 0.5) + "  " + std::to_string(-i) + "   7 \n";
    if (i % 37 == 0) text += "# a comment\n\n";
  }
  const std::string path = write_file("stretches.txt", text);
  set_thread_count(1);
  const PeptText one = read_pept_text(path);
  set_thread_count(2);
  TextReadOptions small;
  small.min_stretch_bytes = 64;
  const PeptText two = read_pept_text(path, small);
  set_thread_count(0);
  ASSERT_EQ(one.table.rows(), 400u);
  EXPECT_EQ(one.table.columns, two.table.columns);
  EXPECT_EQ(one.table.line_of_row, two.table.line_of_row);
  EXPECT_EQ(one.preamble, two.preamble);

  // Two bad lines, one in each half: the message names the first.
  std::string bad = text;
  bad.replace(bad.find("\n50 "), 4, "\n5x ");
  bad.replace(bad.find("\n350 "), 5, "\n35x ");
  set_thread_count(2);
  const std::string message = error_of([&] { read_pept_text(write_file("bad.txt", bad), small); });
  set_thread_count(0);
  EXPECT_NE(message.find("column 1"), std::string::npos) << message;
  EXPECT_NE(message.find("'5x'"), std::string::npos) << message;
}

// A cut last line is dropped with its line number when stretches are parsed on threads, and
// refused with --strict.
TEST(PeptInput, CutLastLineInTheLastStretch) {
  std::string text = kAdacHeader;
  for (int i = 0; i < 200; ++i) text += std::to_string(i) + " 1 2 3 4\n";
  text += "200 1 2";
  const std::string path = write_file("cut_stretches.txt", text);
  TextReadOptions small;
  small.min_stretch_bytes = 64;
  set_thread_count(2);
  const PeptText t = read_pept_text(path, small);
  small.strict = true;
  const std::string message = error_of([&] { read_pept_text(path, small); });
  set_thread_count(0);
  EXPECT_EQ(t.table.rows(), 200u);
  EXPECT_EQ(t.truncated_line, 208);
  EXPECT_NE(message.find("line 208"), std::string::npos) << message;
}
