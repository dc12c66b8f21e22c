// ctest-labels: restart unit
// The HDF5 checkpoint file (checkpoint/checkpoint_file.h): what is written is read back
// exactly, and every kind of misfit is an error that names the dataset and the problem.
#include <rc_fdem/checkpoint/checkpoint_file.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace rc_fdem::checkpoint;

namespace
{
  struct Point
  {
    double       a, b;
    unsigned int c;
  };
  struct WiderPoint
  {
    double       a, b;
    unsigned int c, d;
    double       e;
  };

  std::string
  scratch(const std::string &name)
  {
    return (std::filesystem::temp_directory_path() / ("rc_fdem_checkpoint_file_test_" + name)).string();
  }

  // The error text of `f`, or "" if it threw nothing.
  template <typename F>
  std::string
  error_of(F f)
  {
    try
      {
        f();
      }
    catch (const CheckpointError &e)
      {
        return e.what();
      }
    return "";
  }

  void
  write_sample(const std::string &file)
  {
    CheckpointWriter out(file);
    out.write("a/b/doubles", std::vector<double>{1.5, -0.0, 1e-300, 3.0});
    out.write("a/uints", std::vector<unsigned int>{7, 8});
    out.write("counter", 123456789012345UL);
    out.write("text", std::string("rc_fdem"));
    out.write("empty", std::vector<double>{});
    out.write("points", std::vector<Point>{{1, 2, 3}, {4, 5, 6}});
    Scope group(out, "group");
    group.write("value", 2.5);
    out.close();
  }
} // namespace

TEST(CheckpointFile, RoundTripIsExact)
{
  const std::string file = scratch("round_trip.h5");
  write_sample(file);
  const CheckpointReader in(file);
  std::vector<double>    d;
  in.read("a/b/doubles", d);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0], 1.5);
  EXPECT_TRUE(std::signbit(d[1]));
  EXPECT_EQ(d[2], 1e-300);
  std::vector<unsigned int> u;
  in.read_sized("a/uints", u, 2);
  EXPECT_EQ(u[1], 8u);
  EXPECT_EQ(in.read_value<unsigned long>("counter"), 123456789012345UL);
  EXPECT_EQ(in.read_string("text"), "rc_fdem");
  in.read("empty", d);
  EXPECT_TRUE(d.empty());
  std::vector<Point> p;
  in.read("points", p);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].b, 5.0);
  EXPECT_EQ(p[1].c, 6u);
  EXPECT_EQ(Scope(in, "group").read_value<double>("value"), 2.5);
  EXPECT_TRUE(in.has("a/b/doubles"));
  EXPECT_FALSE(in.has("a/c/doubles"));
  std::filesystem::remove(file);
}

TEST(CheckpointFile, MisfitsAreNamedErrors)
{
  const std::string file = scratch("misfits.h5");
  write_sample(file);
  const CheckpointReader in(file);
  std::vector<double>    d;
  std::vector<unsigned int> u;
  std::vector<WiderPoint>   w;
  EXPECT_NE(error_of([&] { in.read("a/missing", d); }).find("dataset 'a/missing' is missing"), std::string::npos);
  EXPECT_NE(error_of([&] { in.read("a/uints", d); }).find("does not hold 64-bit floating point"),
            std::string::npos);
  EXPECT_NE(error_of([&] { in.read_sized("a/uints", u, 3); }).find("does not hold 3 values"),
            std::string::npos);
  EXPECT_NE(error_of([&] { in.read("points", w); }).find("holds records of " + std::to_string(sizeof(Point)) +
                                                         " bytes, this program's are " +
                                                         std::to_string(sizeof(WiderPoint))),
            std::string::npos);
  std::filesystem::remove(file);
}

TEST(CheckpointFile, ForeignAndTruncatedFilesAreRefused)
{
  const std::string text = scratch("text.h5");
  std::ofstream(text) << "time_s,step\n0,0\n";
  EXPECT_NE(error_of([&] { CheckpointReader r(text); }).find("not an HDF5 file"), std::string::npos);
  EXPECT_NE(error_of([&] { CheckpointReader r(scratch("no_such_file.h5")); }).find("no such checkpoint file"),
            std::string::npos);

  const std::string file = scratch("truncated.h5");
  write_sample(file);
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  EXPECT_NE(error_of([&] { CheckpointReader r(file); }).find("truncated or damaged"), std::string::npos);
  std::filesystem::remove(file);
  std::filesystem::remove(text);
}
