// The HDF5 layer: round trips, time series with shared clocks, chunking, safe output files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "sfb/core/error.hpp"
#include "sfb/schema/address.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/schema/timeseries.hpp"
#include "sfb/schema/write.hpp"

using namespace sfb::schema;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "sfb_schema_tests";
  fs::create_directories(dir);
  return (dir / name).string();
}

const Provenance kProvenance{"test", "test --flag", {{"scene", "a = 1\n"}}, 42};

}  // namespace

TEST(H5, RoundTripsArraysAttributesAndStrings) {
  const std::string p = temp_path("roundtrip.h5");
  {
    OutputFile out(p, true, kProvenance);
    const Group g = out.group("measurements/test");
    write_vector<double>(g, "x", {1.5, 2.5, 3.5}, "m");
    const std::vector<std::uint16_t> img(64 * 64, 7);
    write_array(g, "image", img.data(), {64, 64}, "1", kDeflateLevel);
    write_scalar<std::int64_t>(g, "n", 12, "1");
    write_string(g, "note", "héllo");
    g.set_attr("pixel_size", 1e-4);
    g.set_attr("shape", std::vector<std::int64_t>{3, 4});
    out.commit();
  }
  const File f = File::open_read(p);
  const Group g = f.root().group("measurements/test");
  EXPECT_EQ(g.dataset("x").read<double>(), (std::vector<double>{1.5, 2.5, 3.5}));
  EXPECT_EQ(g.dataset("x").attr_string("unit"), "m");
  EXPECT_EQ(g.dataset("image").shape(), (Shape{64, 64}));
  EXPECT_EQ(g.dataset("image").read<int>().at(100), 7);
  EXPECT_EQ(g.dataset("n").read<std::int64_t>().at(0), 12);
  EXPECT_EQ(g.dataset("note").read_string(), "héllo");
  EXPECT_EQ(g.attr_numbers("pixel_size")->at(0), 1e-4);
  EXPECT_EQ(g.attr_numbers("shape")->size(), 2u);
  EXPECT_EQ(f.root().dataset("parameters/command_line").read_string(), "test --flag");
  EXPECT_EQ(f.root().dataset("parameters/input/scene").read_string(), "a = 1\n");
  EXPECT_EQ(f.root().dataset("parameters/seed").read<std::uint64_t>().at(0), 42u);
  EXPECT_EQ(f.root().group("h5md/creator").attr_string("name"), "test");
  EXPECT_THROW(g.dataset("missing"), sfb::InputError);
  EXPECT_FALSE(f.root().has("measurements/nothing/deeper"));
}

TEST(H5, TimeSeriesShareOneClockThroughHardLinks) {
  const std::string p = temp_path("series.h5");
  {
    OutputFile out(p, true, kProvenance);
    const Group particles = out.group("particles/all");
    auto pos = TimeSeries::create<double>(particles, "position", {2, 3}, "m");
    auto rad = TimeSeries::create<double>(particles, "radius", {2}, "m", pos.clock());
    for (int frame = 0; frame < 5; ++frame) {
      pos.clock()->tick(frame * 10, frame * 0.5);
      const std::vector<double> x = {1.0 * frame, 2, 3, 4, 5, 6}, r = {0.1, 0.2};
      pos.write_current(x.data());
      rad.write_current(r.data());
      out.flush();
    }
    out.commit();
  }
  const File f = File::open_read(p);
  const Group root = f.root();
  const SeriesView pos = open_series(root.group("particles/all/position"));
  const SeriesView rad = open_series(root.group("particles/all/radius"));
  EXPECT_EQ(pos.frames(), 5u);
  EXPECT_EQ(pos.frame, (Shape{2, 3}));
  EXPECT_EQ(rad.time, pos.time);
  EXPECT_EQ(pos.step.back(), 40);
  EXPECT_EQ(pos.read_frame<double>(3).at(0), 3.0);
  // Hard links: the two elements' `time` are one object.
  H5O_info_t a, b;
  H5Oget_info_by_name2(root.id(), "particles/all/position/time", &a, H5O_INFO_BASIC, H5P_DEFAULT);
  H5Oget_info_by_name2(root.id(), "particles/all/radius/time", &b, H5O_INFO_BASIC, H5P_DEFAULT);
  EXPECT_EQ(a.addr, b.addr);
  EXPECT_EQ(a.rc, 2u);
}

TEST(H5, ChunksHoldWholeFramesBetween8KiBAnd1MiB) {
  EXPECT_EQ(chunk_shape({24500, 3}, 8), (Shape{1, 24500, 3}));  // 588 KB: one frame
  EXPECT_EQ(chunk_shape({10}, 8), (Shape{103, 10}));            // small frames grouped to 8 KiB
  const Shape big = chunk_shape({2000, 2000}, 8);               // 32 MB frame: split
  EXPECT_EQ(big[0], 1u);
  EXPECT_LE(big[1] * big[2] * 8, 1024u * 1024u);
  EXPECT_GE(big[1] * big[2] * 8, 8u * 1024u);
  EXPECT_EQ(chunk_shape({}, 8)[0], 1024u);
}

TEST(OutputFile, RefusesToOverwriteWithoutForce) {
  const std::string p = temp_path("exists.h5");
  {
    OutputFile out(p, true, kProvenance);
    out.commit();
  }
  EXPECT_THROW(OutputFile(p, false, kProvenance), sfb::InputError);
  EXPECT_NO_THROW(OutputFile(p, true, kProvenance));
  EXPECT_THROW(OutputFile(temp_path("no/such/dir.h5"), true, kProvenance), sfb::InputError);
}

// An output that is one of the run's inputs, or a folder, is refused even with --force: at the
// start if the input was read before, else at commit(), which then leaves the input intact.
TEST(OutputFile, NeverReplacesAnInputOrAFolder) {
  const std::string read_first = temp_path("read_first.h5"), read_later = temp_path("later.h5");
  for (const std::string& p : {read_first, read_later}) {
    OutputFile out(p, true, kProvenance);
    out.commit();
  }
  File::open_read(read_first);
  EXPECT_THROW(OutputFile(read_first, true, kProvenance), sfb::InputError);
  const auto size = fs::file_size(read_later);
  {
    OutputFile out(read_later, true, kProvenance);
    out.group("more").set_attr("x", std::string("y"));
    File::open_read(read_later);
    EXPECT_THROW(out.commit(), sfb::InputError);
  }
  EXPECT_EQ(size, fs::file_size(read_later));
  EXPECT_FALSE(fs::exists(read_later + ".partial"));
  fs::create_directories(temp_path("a_folder"));
  EXPECT_THROW(OutputFile(temp_path("a_folder"), true, kProvenance), sfb::InputError);
  EXPECT_THROW(File::open_read(temp_path("a_folder")), sfb::InputError);
}

TEST(OutputFile, UncommittedLeavesNothingBehind) {
  const std::string p = temp_path("uncommitted.h5");
  fs::remove(p);
  {
    OutputFile out(p, true, kProvenance);
    EXPECT_TRUE(fs::exists(out.partial_path()));
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".partial"));
}

TEST(OutputFile, KilledWriterLeavesAReadablePartialFile) {
  const std::string p = temp_path("killed.h5");
  fs::remove(p + ".partial");
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t child = fork();
  if (child == 0) {
    OutputFile out(p, true, kProvenance);
    auto ts = TimeSeries::create<double>(out.group("observables"), "signal", {}, "Pa");
    for (int i = 0; i < 3; ++i) {
      const double v = i;
      ts.append(i, i * 0.1, &v);
      out.flush();
    }
    char c = 'x';
    if (write(pipe_fd[1], &c, 1) != 1) _exit(3);
    pause();  // killed here, mid-run
    _exit(0);
  }
  char c;
  ASSERT_EQ(read(pipe_fd[0], &c, 1), 1);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  ASSERT_TRUE(fs::exists(p + ".partial"));
  const File f = File::open_read(p + ".partial");
  const SeriesView s = open_series(f.root().group("observables/signal"));
  EXPECT_EQ(s.frames(), 3u);
  EXPECT_EQ(s.value.read<double>().back(), 2.0);
}

TEST(Address, SplitsFileAndObject) {
  EXPECT_EQ(parse_address("run.h5:/observables/pressure_drop").file, "run.h5");
  EXPECT_EQ(parse_address("run.h5:/observables/pressure_drop").object,
            "/observables/pressure_drop");
  EXPECT_EQ(parse_address("dir:x/run.h5:/a").file, "dir:x/run.h5");
  EXPECT_EQ(parse_address("signal.csv").object, "");
  EXPECT_TRUE(looks_like_hdf5("a/b.h5"));
  EXPECT_FALSE(looks_like_hdf5("a/b.csv"));
}
