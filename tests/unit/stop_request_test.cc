// ctest-labels: unit restart
// The graceful stop (checkpoint/stop_request.h): one request per stop, also when the
// signal comes twice at once, as `timeout` sends it; a second one later ends the program.
#include <rc_fdem/checkpoint/stop_request.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

using namespace rc_fdem::checkpoint;

namespace
{
  // each case in a freshly started copy of this program: the flag is process-wide
  class StopRequest : public ::testing::Test
  {
  protected:
    static void
    SetUpTestSuite()
    {
      GTEST_FLAG_SET(death_test_style, "threadsafe");
    }
  };

  // raise() runs the handler before it returns: the second signal finds the first handled
  void
  signal_twice_then_exit(const int signal_number)
  {
    install_stop_handlers();
    std::raise(signal_number);
    std::raise(signal_number);
    std::exit(stop_requested() && stop_signal() == signal_number ? 4 : 1);
  }

  void
  signal_twice_more_than_two_seconds_apart(const int signal_number)
  {
    install_stop_handlers();
    std::raise(signal_number);
    std::this_thread::sleep_for(std::chrono::milliseconds(2100));
    std::raise(signal_number);
    std::exit(4); // not reached: the second signal ends the program
  }
} // namespace

TEST_F(StopRequest, ASignalDeliveredTwiceAtOnceIsOneStop)
{
  // before session 16 the first signal's handler restored the default action, so a
  // second copy (timeout signals the process, then its process group) killed the run
  // before it wrote its checkpoint
  EXPECT_EXIT(signal_twice_then_exit(SIGTERM), ::testing::ExitedWithCode(4), "");
  EXPECT_EXIT(signal_twice_then_exit(SIGINT), ::testing::ExitedWithCode(4), "");
}

TEST_F(StopRequest, ASecondSignalLaterEndsTheProgramAtOnce)
{
  EXPECT_EXIT(signal_twice_more_than_two_seconds_apart(SIGINT), ::testing::KilledBySignal(SIGINT), "");
}

TEST_F(StopRequest, TheProgramsOwnRequestNamesNoSignal)
{
  EXPECT_FALSE(stop_requested());
  request_stop();
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal(), 0);
}
