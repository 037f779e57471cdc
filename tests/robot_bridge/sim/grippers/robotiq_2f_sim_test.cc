// The simulated Robotiq URCap socket, spoken to in raw request lines.
#include "robot_bridge/sim/grippers/robotiq_2f_sim.h"

#include <gtest/gtest.h>

#include <thread>

#include "robot_bridge/net/tcp_socket.h"

namespace graspd {
namespace {

using std::chrono::milliseconds;

class Robotiq2fSimTest : public ::testing::Test {
 protected:
  void Start(double object_width_m = 0.0) {
    Robotiq2fSimConfig config;
    config.port = 0;
    config.finger_speed_m_s = 0.5;
    config.object_width_m = object_width_m;
    config.activation_time_s = 0.05;
    auto sim = Robotiq2fSim::Start(config);
    ASSERT_TRUE(sim.ok()) << sim.error().ToString();
    sim_ = std::move(sim).value();
    auto stream = net::TcpStream::Connect("127.0.0.1", sim_->port(), milliseconds(1000));
    ASSERT_TRUE(stream.ok());
    stream_ = std::move(stream).value();
  }
  void SetUp() override { Start(); }

  std::string Get(const std::string& variable) {
    if (stream_.WriteAll("GET " + variable + "\n")) return "<write failed>";
    Result<std::string> line = stream_.ReadLine(milliseconds(2000));
    return line.ok() ? *line : "<" + line.error().message + ">";
  }
  // SET replies are the three bytes "ack" with no terminator.
  std::string ReadBytes(std::size_t n) {
    std::string bytes(n, '\0');
    if (stream_.ReadExact(reinterpret_cast<std::uint8_t*>(bytes.data()), n, milliseconds(2000))) {
      return "<timeout>";
    }
    return bytes;
  }
  std::string Set(const std::string& assignments) {
    if (stream_.WriteAll("SET " + assignments + "\n")) return "<write failed>";
    return ReadBytes(3);
  }
  void Activate() {
    ASSERT_EQ(Set("ACT 1"), "ack");
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (Get("STA") != "STA 3" && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(milliseconds(5));
    }
    ASSERT_EQ(Get("STA"), "STA 3");
  }
  std::string WaitWhileMoving() {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    std::string object = Get("OBJ");
    while (object == "OBJ 0" && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(milliseconds(5));
      object = Get("OBJ");
    }
    return object;
  }

  std::unique_ptr<Robotiq2fSim> sim_;
  net::TcpStream stream_;
};

TEST_F(Robotiq2fSimTest, ActivationTakesStaFromZeroToThree) {
  EXPECT_EQ(Get("STA"), "STA 0");
  EXPECT_EQ(Get("ACT"), "ACT 0");
  ASSERT_EQ(Set("ACT 1"), "ack");
  EXPECT_EQ(Get("ACT"), "ACT 1");
  Activate();
  ASSERT_EQ(Set("ACT 0"), "ack");
  EXPECT_EQ(Get("STA"), "STA 0");
}

TEST_F(Robotiq2fSimTest, MotionBeforeActivationFaultsAndMovesNothing) {
  ASSERT_EQ(Set("POS 255"), "ack");
  ASSERT_EQ(Set("GTO 1"), "ack");
  EXPECT_EQ(Get("FLT"), "FLT 5");
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_DOUBLE_EQ(sim_->width_m(), 0.085);
  EXPECT_EQ(Get("POS"), "POS 0");
  Activate();
  EXPECT_EQ(Get("FLT"), "FLT 0");  // activation clears the fault
}

TEST_F(Robotiq2fSimTest, MergedRequestLinesAreEachAnswered) {
  Activate();
  ASSERT_FALSE(stream_.WriteAll("SET POS 100\nSET GTO 1\n"));
  EXPECT_EQ(ReadBytes(6), "ackack");
  ASSERT_FALSE(stream_.WriteAll("GET PRE\nGET GTO\n"));
  Result<std::string> first = stream_.ReadLine(milliseconds(2000));
  Result<std::string> second = stream_.ReadLine(milliseconds(2000));
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(*first, "PRE 100");
  EXPECT_EQ(*second, "GTO 1");
  EXPECT_EQ(WaitWhileMoving(), "OBJ 3");
  EXPECT_EQ(Get("POS"), "POS 100");
  EXPECT_NEAR(sim_->width_m(), 0.085 * (1.0 - 100.0 / 255.0), 1e-9);
}

TEST_F(Robotiq2fSimTest, ARequestSplitAcrossWritesIsAnswered) {
  ASSERT_FALSE(stream_.WriteAll("GE"));
  std::this_thread::sleep_for(milliseconds(20));
  ASSERT_FALSE(stream_.WriteAll("T S"));
  std::this_thread::sleep_for(milliseconds(20));
  ASSERT_FALSE(stream_.WriteAll("TA\r\n"));
  Result<std::string> line = stream_.ReadLine(milliseconds(2000));
  ASSERT_TRUE(line.ok());
  EXPECT_EQ(*line, "STA 0");
  ASSERT_FALSE(stream_.WriteAll("SET A"));
  std::this_thread::sleep_for(milliseconds(20));
  ASSERT_FALSE(stream_.WriteAll("CT 1\n"));
  EXPECT_EQ(ReadBytes(3), "ack");
}

TEST_F(Robotiq2fSimTest, UnknownOrMalformedRequestsAnswerAQuestionMark) {
  for (const char* request : {"HELLO\n", "GET XYZ\n", "GET\n", "SET POS 300\n", "SET POS\n",
                              "SET XYZ 1\n", "SET GTO 2\n", "SET POS 1x\n"}) {
    ASSERT_FALSE(stream_.WriteAll(request));
    Result<std::string> line = stream_.ReadLine(milliseconds(2000));
    ASSERT_TRUE(line.ok()) << request;
    EXPECT_EQ(*line, "?") << request;
  }
  ASSERT_FALSE(stream_.WriteAll("\n"));  // empty lines get no reply
  EXPECT_EQ(Get("PRE"), "PRE 0");        // nothing was applied, the connection still works
  EXPECT_EQ(sim_->request_count(), 10u);
}

TEST_F(Robotiq2fSimTest, OpeningInsideAnObjectStopsWithObj1) {
  Activate();
  ASSERT_EQ(Set("POS 255 GTO 1"), "ack");
  EXPECT_EQ(WaitWhileMoving(), "OBJ 3");
  sim_->SetObjectWidth(0.03);  // a ring around the closed fingers
  ASSERT_EQ(Set("POS 0"), "ack");
  EXPECT_EQ(WaitWhileMoving(), "OBJ 1");
  EXPECT_NEAR(sim_->width_m(), 0.03, 1e-9);
}

TEST_F(Robotiq2fSimTest, ClosingOnAnObjectStopsWithObj2AndGtoZeroStops) {
  Activate();
  sim_->SetObjectWidth(0.04);
  ASSERT_EQ(Set("POS 255 SPE 255 FOR 128 GTO 1"), "ack");
  EXPECT_EQ(WaitWhileMoving(), "OBJ 2");
  EXPECT_NEAR(sim_->width_m(), 0.04, 1e-9);
  EXPECT_EQ(Get("FOR"), "FOR 128");
  ASSERT_EQ(Set("POS 0"), "ack");
  ASSERT_EQ(Set("GTO 0"), "ack");
  const double held = sim_->width_m();
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_DOUBLE_EQ(sim_->width_m(), held);
}

}  // namespace
}  // namespace graspd
