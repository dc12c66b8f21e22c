// ctest-labels: io pictures
// The output folder rule with a pictures/ folder (doc/output.md): a run folder holding the
// pictures/ folder of scripts/crack_pictures.py (its own marker, only the files it lists)
// is rc_fdem's and is replaced by the next run; a pictures/ folder without that marker (or
// whose marker lists nothing), with a file it does not list, or with a subfolder makes the
// run folder foreign.
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/output/output_directory.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace rc_fdem;
namespace fs = std::filesystem;

namespace
{
  const fs::path work = fs::absolute("output_directory_pictures_scratch"); // not the program's own name
  const std::string scene = (work / "scene.prm").string();
  const fs::path run_folder = work / "out";

  // A finished run's folder with summary.json, and pictures/ with crack_pattern.png.
  void
  make_run_folder(const bool pictures_marker = true)
  {
    fs::remove_all(work);
    fs::create_directories(run_folder / "pictures");
    std::ofstream(scene) << "# stand-in\n";
    std::ofstream(run_folder / output::OutputDirectory::marker_name)
      << "rc_fdem output folder: rc_fdem wrote the files listed below\nfiles:\npictures\nsummary.json\n";
    std::ofstream(run_folder / "summary.json") << "{}\n";
    if (pictures_marker)
      std::ofstream(run_folder / "pictures" / output::OutputDirectory::marker_name)
        << "rc_fdem output folder (crack pictures of scripts/crack_pictures.py): ...\nfiles:\n"
           "crack_pattern.png\ndeflection_and_force.png\n";
    std::ofstream(run_folder / "pictures" / "crack_pattern.png") << "png\n";
  }

  // The InputError message of checking the folder; empty if it is accepted.
  std::string
  refusal()
  {
    try
      {
        output::OutputDirectory folder(run_folder.string(), scene);
        return "";
      }
    catch (const InputError &e)
      {
        return e.what();
      }
  }
} // namespace

TEST(OutputDirectoryPictures, OurPicturesFolderIsReplacedWithTheRunFolder)
{
  make_run_folder();
  ASSERT_EQ(refusal(), "");
  {
    output::OutputDirectory folder(run_folder.string(), scene);
    folder.create();
    std::ofstream(fs::path(folder.path()) / "summary.json") << "{\"new\": 1}\n";
    folder.commit();
  }
  EXPECT_TRUE(fs::is_regular_file(run_folder / "summary.json"));
  EXPECT_FALSE(fs::exists(run_folder / "pictures")); // the new run made none
  EXPECT_FALSE(fs::exists(work / "out.partial"));
}

TEST(OutputDirectoryPictures, APicturesFolderWithoutItsMarkerIsForeign)
{
  make_run_folder(false);
  const std::string why = refusal();
  EXPECT_NE(why.find("pictures"), std::string::npos) << why;
  EXPECT_NE(why.find("did not write"), std::string::npos) << why;
  EXPECT_TRUE(fs::exists(run_folder / "pictures" / "crack_pattern.png"));
}

TEST(OutputDirectoryPictures, AFileAddedToPicturesIsForeign)
{
  make_run_folder();
  std::ofstream(run_folder / "pictures" / "notes.txt") << "mine\n";
  const std::string why = refusal();
  EXPECT_NE(why.find("notes.txt"), std::string::npos) << why;
}

TEST(OutputDirectoryPictures, NoFolderInsidePictures)
{
  make_run_folder();
  fs::create_directories(run_folder / "pictures" / "pictures");
  const std::string why = refusal();
  EXPECT_NE(why.find("pictures"), std::string::npos) << why;
  EXPECT_NE(why.find("did not write"), std::string::npos) << why;
}

TEST(OutputDirectoryPictures, OnlyAFolderNamedPicturesCounts)
{
  make_run_folder();
  fs::rename(run_folder / "pictures", run_folder / "figures");
  const std::string why = refusal();
  EXPECT_NE(why.find("figures"), std::string::npos) << why;
}

TEST(OutputDirectoryPictures, APicturesMarkerWithoutItsListIsForeign)
{
  make_run_folder();
  std::ofstream(run_folder / "pictures" / output::OutputDirectory::marker_name)
    << "rc_fdem output folder (in progress): ...\n";
  const std::string why = refusal();
  EXPECT_NE(why.find("lists no files"), std::string::npos) << why;
}
