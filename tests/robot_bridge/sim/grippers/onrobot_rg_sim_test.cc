// The simulated Compute Box, spoken to in raw Modbus TCP frames.
#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "robot_bridge/net/tcp_socket.h"

namespace graspd {
namespace {

using Bytes = std::vector<std::uint8_t>;
using std::chrono::milliseconds;

void PushWord(Bytes& bytes, int word) {
  bytes.push_back(static_cast<std::uint8_t>(word >> 8));
  bytes.push_back(static_cast<std::uint8_t>(word & 0xff));
}

// MBAP header (transaction, protocol 0, length, unit) in front of a PDU.
Bytes Frame(int transaction, int unit, const Bytes& pdu) {
  Bytes frame;
  PushWord(frame, transaction);
  PushWord(frame, 0);
  PushWord(frame, static_cast<int>(pdu.size()) + 1);
  frame.push_back(static_cast<std::uint8_t>(unit));
  frame.insert(frame.end(), pdu.begin(), pdu.end());
  return frame;
}

Bytes ReadHolding(int transaction, int unit, int address, int count) {
  Bytes pdu{0x03};
  PushWord(pdu, address);
  PushWord(pdu, count);
  return Frame(transaction, unit, pdu);
}

Bytes WriteMultiple(int transaction, int unit, int address, const std::vector<int>& words) {
  Bytes pdu{0x10};
  PushWord(pdu, address);
  PushWord(pdu, static_cast<int>(words.size()));
  pdu.push_back(static_cast<std::uint8_t>(2 * words.size()));
  for (int word : words) PushWord(pdu, word);
  return Frame(transaction, unit, pdu);
}

Bytes WriteSingle(int transaction, int unit, int address, int word) {
  Bytes pdu{0x06};
  PushWord(pdu, address);
  PushWord(pdu, word);
  return Frame(transaction, unit, pdu);
}

struct Reply {
  int transaction = -1;
  int unit = -1;
  Bytes pdu;
  int Word(std::size_t at) const { return (pdu[at] << 8) | pdu[at + 1]; }
};

Reply ReadReply(net::TcpStream& stream) {
  std::uint8_t header[7];
  Reply reply;
  if (stream.ReadExact(header, 7, milliseconds(2000))) return reply;
  const int length = (header[4] << 8) | header[5];
  reply.pdu.resize(static_cast<std::size_t>(length - 1));
  if (stream.ReadExact(reply.pdu.data(), reply.pdu.size(), milliseconds(2000))) return reply;
  reply.transaction = (header[0] << 8) | header[1];
  reply.unit = header[6];
  return reply;
}

class OnRobotRgSimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    OnRobotRgSimConfig config;
    config.port = 0;
    config.finger_speed_m_s = 0.5;
    auto sim = OnRobotRgSim::Start(config);
    ASSERT_TRUE(sim.ok()) << sim.error().ToString();
    sim_ = std::move(sim).value();
    auto stream = net::TcpStream::Connect("127.0.0.1", sim_->port(), milliseconds(1000));
    ASSERT_TRUE(stream.ok());
    stream_ = std::move(stream).value();
  }
  std::unique_ptr<OnRobotRgSim> sim_;
  net::TcpStream stream_;
};

TEST_F(OnRobotRgSimTest, ARequestSplitAcrossWritesIsAnswered) {
  const Bytes request = ReadHolding(0x1234, 65, 267, 2);
  ASSERT_FALSE(stream_.WriteAll(std::span(request.data(), 3)));
  std::this_thread::sleep_for(milliseconds(20));
  ASSERT_FALSE(stream_.WriteAll(std::span(request.data() + 3, 6)));
  std::this_thread::sleep_for(milliseconds(20));
  ASSERT_FALSE(stream_.WriteAll(std::span(request.data() + 9, request.size() - 9)));
  const Reply reply = ReadReply(stream_);
  EXPECT_EQ(reply.transaction, 0x1234);
  EXPECT_EQ(reply.unit, 65);
  ASSERT_EQ(reply.pdu.size(), 6u);
  EXPECT_EQ(reply.pdu[0], 0x03);
  EXPECT_EQ(reply.pdu[1], 4);
  EXPECT_EQ(reply.Word(2), 1600);  // RG6 fully open: 160.0 mm
  EXPECT_EQ(reply.Word(4), 0);     // not busy, no grip
}

TEST_F(OnRobotRgSimTest, TwoRequestsMergedInOneWriteAreBothAnswered) {
  Bytes both = WriteMultiple(7, 65, 0, {400, 500, 1});  // 40 N, 50 mm, grip
  const Bytes status = ReadHolding(8, 65, 268, 1);
  both.insert(both.end(), status.begin(), status.end());
  ASSERT_FALSE(stream_.WriteAll(both));
  const Reply written = ReadReply(stream_);
  EXPECT_EQ(written.transaction, 7);
  ASSERT_EQ(written.pdu.size(), 5u);
  EXPECT_EQ(written.pdu[0], 0x10);
  EXPECT_EQ(written.Word(1), 0);
  EXPECT_EQ(written.Word(3), 3);
  const Reply read = ReadReply(stream_);
  EXPECT_EQ(read.transaction, 8);
  ASSERT_EQ(read.pdu.size(), 4u);
  EXPECT_EQ(read.Word(2) & 1, 1);  // busy: the grip has started
  EXPECT_EQ(sim_->request_count(), 2u);
}

TEST_F(OnRobotRgSimTest, AnotherUnitGetsTheGatewayExceptionAndChangesNothing) {
  ASSERT_FALSE(stream_.WriteAll(WriteMultiple(1, 66, 0, {400, 0, 1})));
  const Reply reply = ReadReply(stream_);
  EXPECT_EQ(reply.unit, 66);
  ASSERT_EQ(reply.pdu.size(), 2u);
  EXPECT_EQ(reply.pdu[0], 0x90);  // 0x10 | exception
  EXPECT_EQ(reply.pdu[1], 0x0B);  // gateway target device failed to respond
  EXPECT_FALSE(sim_->busy());
  EXPECT_DOUBLE_EQ(sim_->width_m(), 0.16);
  // The connection still serves unit 65.
  ASSERT_FALSE(stream_.WriteAll(ReadHolding(2, 65, 267, 1)));
  EXPECT_EQ(ReadReply(stream_).Word(2), 1600);
}

TEST_F(OnRobotRgSimTest, ReadOnlyAndMissingRegistersGetIllegalDataAddress) {
  ASSERT_FALSE(stream_.WriteAll(WriteSingle(3, 65, 267, 0)));
  Reply reply = ReadReply(stream_);
  ASSERT_EQ(reply.pdu.size(), 2u);
  EXPECT_EQ(reply.pdu[0], 0x86);
  EXPECT_EQ(reply.pdu[1], 0x02);
  ASSERT_FALSE(stream_.WriteAll(ReadHolding(4, 65, 1000, 1)));
  reply = ReadReply(stream_);
  ASSERT_EQ(reply.pdu.size(), 2u);
  EXPECT_EQ(reply.pdu[0], 0x83);
  EXPECT_EQ(reply.pdu[1], 0x02);
}

TEST_F(OnRobotRgSimTest, GripOnAnObjectSetsGripDetectedAndStopHolds) {
  sim_->SetObjectWidth(0.08);
  ASSERT_FALSE(stream_.WriteAll(WriteMultiple(1, 65, 0, {400, 0, 1})));
  ReadReply(stream_);
  int status = 1;
  int width = 0;
  for (int transaction = 2; (status & 1) != 0 && transaction < 2000; ++transaction) {
    std::this_thread::sleep_for(milliseconds(5));
    ASSERT_FALSE(stream_.WriteAll(ReadHolding(transaction, 65, 267, 2)));
    const Reply reply = ReadReply(stream_);
    ASSERT_EQ(reply.pdu.size(), 6u);
    width = reply.Word(2);
    status = reply.Word(4);
  }
  EXPECT_EQ(width, 800);
  EXPECT_EQ(status, 2);  // not busy, grip detected

  ASSERT_FALSE(stream_.WriteAll(WriteMultiple(5000, 65, 0, {400, 1600, 1})));  // open
  ReadReply(stream_);
  ASSERT_FALSE(stream_.WriteAll(WriteSingle(5001, 65, 2, 8)));  // stop
  EXPECT_EQ(ReadReply(stream_).pdu[0], 0x06);
  EXPECT_FALSE(sim_->busy());
  EXPECT_LT(sim_->width_m(), 0.16);
}

TEST_F(OnRobotRgSimTest, DropConnectionsClosesClientsAndKeepsListening) {
  // One exchange first: the simulator has then accepted this connection.
  ASSERT_FALSE(stream_.WriteAll(ReadHolding(1, 65, 267, 1)));
  ASSERT_EQ(ReadReply(stream_).transaction, 1);
  sim_->DropConnections();
  std::uint8_t byte = 0;
  MaybeError closed = stream_.ReadExact(&byte, 1, milliseconds(2000));
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->code, ErrorCode::kFailedPrecondition);
  auto again = net::TcpStream::Connect("127.0.0.1", sim_->port(), milliseconds(1000));
  ASSERT_TRUE(again.ok());
  ASSERT_FALSE(again->WriteAll(ReadHolding(9, 65, 267, 1)));
  EXPECT_EQ(ReadReply(*again).transaction, 9);
}

TEST(OnRobotRgSimStartTest, BadConfigurationIsRefused) {
  OnRobotRgSimConfig config;
  config.port = 0;
  config.model = "rg9";
  EXPECT_EQ(OnRobotRgSim::Start(config).error().field, "model");
  config.model = "rg2";
  config.finger_speed_m_s = 0.0;
  EXPECT_EQ(OnRobotRgSim::Start(config).error().field, "finger_speed_m_s");
  config.finger_speed_m_s = 0.1;
  config.host = "localhost";
  EXPECT_EQ(OnRobotRgSim::Start(config).error().field, "host");
}

}  // namespace
}  // namespace graspd
