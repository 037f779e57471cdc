#include "robot_bridge/ur/external_control/control_script.h"

#include <cctype>
#include <sstream>

namespace graspd::ur {
namespace {

// The header lines (GRASPD_*) are what ParseControlScript reads back; keep
// them one per line, "NAME = value", before any other statement.
constexpr const char* kProgramBody = R"URSCRIPT(  MULT_JOINTSTATE = 1000000.0
  MODE_STOPPED = -2
  MODE_FORWARD = 3
  TRAJECTORY_CANCEL = -1
  TRAJECTORY_START = 1
  POINT_JOINT_SPLINE = 2
  RESULT_SUCCESS = 0
  RESULT_CANCELED = 1
  RESULT_FAILURE = 2
  global points_left = 0
  global trajectory_running = False
  global spline_q = get_actual_joint_positions()
  global spline_qd = [0, 0, 0, 0, 0, 0]
  global trajectory_handle = 0

  # Cubic Hermite segment from (spline_q, spline_qd) to (q, qd) in t seconds, via servoj.
  def spline_segment(q, qd, t):
    step = get_steptime()
    elapsed = step
    target = [0, 0, 0, 0, 0, 0]
    while elapsed < t:
      s = elapsed / t
      h00 = 2 * s * s * s - 3 * s * s + 1
      h10 = s * s * s - 2 * s * s + s
      h01 = -2 * s * s * s + 3 * s * s
      h11 = s * s * s - s * s
      j = 0
      while j < 6:
        target[j] = h00 * spline_q[j] + h10 * t * spline_qd[j] + h01 * q[j] + h11 * t * qd[j]
        j = j + 1
      end
      servoj(target, t=step, lookahead_time=0.03, gain=300)
      elapsed = elapsed + step
    end
    servoj(q, t=step, lookahead_time=0.03, gain=300)
  end

  thread trajectory_thread():
    result = RESULT_SUCCESS
    while points_left > 0 and result == RESULT_SUCCESS:
      raw = socket_read_binary_integer(21, "trajectory_socket", 1.0)
      if raw[0] != 21:
        result = RESULT_FAILURE
      else:
        q = [raw[1], raw[2], raw[3], raw[4], raw[5], raw[6]]
        qd = [raw[7], raw[8], raw[9], raw[10], raw[11], raw[12]]
        j = 0
        while j < 6:
          q[j] = q[j] / MULT_JOINTSTATE
          qd[j] = qd[j] / MULT_JOINTSTATE
          j = j + 1
        end
        t = raw[20] / MULT_JOINTSTATE
        if raw[19] == POINT_JOINT_SPLINE and t > 0:
          spline_segment(q, qd, t)
        elif t > 0:
          movej(q, t=t, r=0)
        else:
          movej(q)
        end
        spline_q = q
        spline_qd = qd
        enter_critical
        points_left = points_left - 1
        exit_critical
      end
    end
    if result == RESULT_SUCCESS:
      stopj(2.0)
    else:
      stopj(4.0)
    end
    enter_critical
    trajectory_running = False
    socket_send_int(result, "trajectory_socket")
    exit_critical
  end

  # Stops a running trajectory, discards its unread points and reports CANCELED.
  def cancel_trajectory():
    enter_critical
    was_running = trajectory_running
    trajectory_running = False
    exit_critical
    if was_running:
      kill trajectory_handle
      stopj(4.0)
      while points_left > 0:
        socket_read_binary_integer(21, "trajectory_socket", 0.1)
        points_left = points_left - 1
      end
      socket_send_int(RESULT_CANCELED, "trajectory_socket")
    end
  end

  thread script_command_thread():
    while True:
      raw = socket_read_binary_integer(28, "script_command_socket", 1.0)
      if raw[0] == 28:
        if raw[1] == 0:
          zero_ftsensor()
        elif raw[1] == 1:
          set_payload(raw[2] / MULT_JOINTSTATE, [raw[3] / MULT_JOINTSTATE, raw[4] / MULT_JOINTSTATE, raw[5] / MULT_JOINTSTATE])
        elif raw[1] == 2:
          set_tool_voltage(floor(raw[2] / MULT_JOINTSTATE))
        end
      end
    end
  end

  if not socket_open(GRASPD_HOST, GRASPD_REVERSE_PORT, "reverse_socket"):
    textmsg("graspd: cannot reach the bridge's reverse port")
    halt
  end
  if not socket_open(GRASPD_HOST, GRASPD_TRAJECTORY_PORT, "trajectory_socket"):
    textmsg("graspd: cannot reach the bridge's trajectory port")
    halt
  end
  if not socket_open(GRASPD_HOST, GRASPD_SCRIPT_COMMAND_PORT, "script_command_socket"):
    textmsg("graspd: cannot reach the bridge's script-command port")
    halt
  end
  script_command_handle = run script_command_thread()
  read_timeout = GRASPD_READ_TIMEOUT_MS / 1000.0
  control_mode = 0
  while control_mode > MODE_STOPPED:
    params = socket_read_binary_integer(8, "reverse_socket", read_timeout)
    if params[0] != 8:
      textmsg("graspd: watchdog lapsed (no message from the bridge in time), stopping")
      control_mode = MODE_STOPPED
    else:
      if params[1] > 0:
        read_timeout = params[1] / 1000.0
      end
      control_mode = params[8]
      if control_mode == MODE_FORWARD and params[2] == TRAJECTORY_START:
        cancel_trajectory()
        spline_q = get_actual_joint_positions()
        spline_qd = [0, 0, 0, 0, 0, 0]
        points_left = params[3]
        trajectory_running = True
        trajectory_handle = run trajectory_thread()
      elif control_mode != MODE_FORWARD or params[2] == TRAJECTORY_CANCEL:
        cancel_trajectory()
      end
    end
  end
  # Ending: the bridge learns it from the closed sockets, so no result is sent.
  if trajectory_running:
    kill trajectory_handle
  end
  stopj(4.0)
  kill script_command_handle
  socket_close("reverse_socket")
  socket_close("trajectory_socket")
  socket_close("script_command_socket")
  textmsg("graspd: external control ended")
end
)URSCRIPT";

bool SafeHost(const std::string& host) {
  if (host.empty() || host.size() > 253) return false;
  for (char c : host) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != ':') {
      return false;
    }
  }
  return true;
}

std::string Trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  std::size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The integer after "NAME = " on a header line, within [min, max].
std::optional<long> HeaderInt(const std::string& value, long min, long max) {
  if (value.empty() || value.size() > 10) return std::nullopt;
  for (char c : value) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  }
  long v = std::stol(value);
  if (v < min || v > max) return std::nullopt;
  return v;
}

}  // namespace

Result<std::string> MakeControlScript(const ControlScriptParams& params) {
  if (!SafeHost(params.host)) {
    return InvalidArgument("host", "'" + params.host + "' is not a host name or address");
  }
  if (params.reverse_port == 0 || params.trajectory_port == 0 || params.script_command_port == 0) {
    return InvalidArgument("port", "the ports must be bound (non-zero)");
  }
  if (params.read_timeout_ms <= 0) {
    return InvalidArgument("read_timeout_ms", "must be > 0 (0 blocks the robot forever)");
  }
  std::ostringstream out;
  out << "def " << kControlProgramName << "():\n"
      << "  # graspd external control (our own program): follows joint trajectories from the\n"
      << "  # bridge; stops and ends when the bridge goes silent for GRASPD_READ_TIMEOUT_MS.\n"
      << "  GRASPD_HOST = \"" << params.host << "\"\n"
      << "  GRASPD_REVERSE_PORT = " << params.reverse_port << "\n"
      << "  GRASPD_TRAJECTORY_PORT = " << params.trajectory_port << "\n"
      << "  GRASPD_SCRIPT_COMMAND_PORT = " << params.script_command_port << "\n"
      << "  GRASPD_READ_TIMEOUT_MS = " << params.read_timeout_ms << "\n"
      << kProgramBody;
  return out.str();
}

std::optional<Result<ControlScriptParams>> ParseControlScript(const std::string& script) {
  const std::string first_line = std::string("def ") + kControlProgramName + "():";
  std::istringstream in(script);
  std::string line;
  if (!std::getline(in, line) || Trim(line) != first_line) return std::nullopt;
  ControlScriptParams params;
  bool host = false, reverse = false, trajectory = false, script_command = false, timeout = false;
  while (std::getline(in, line)) {
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    if (trimmed.rfind("GRASPD_", 0) != 0) break;  // the header ends at the first statement
    const std::size_t eq = trimmed.find(" = ");
    if (eq == std::string::npos)
      return Result<ControlScriptParams>(InvalidArgument(trimmed, "expected NAME = value"));
    const std::string name = trimmed.substr(0, eq);
    const std::string value = Trim(trimmed.substr(eq + 3));
    auto bad = [&](const char* why) {
      return std::optional<Result<ControlScriptParams>>(InvalidArgument(name, why));
    };
    if (name == "GRASPD_HOST") {
      if (value.size() < 2 || value.front() != '"' || value.back() != '"')
        return bad("not a string");
      params.host = value.substr(1, value.size() - 2);
      if (!SafeHost(params.host)) return bad("not a host name or address");
      host = true;
    } else if (name == "GRASPD_READ_TIMEOUT_MS") {
      std::optional<long> v = HeaderInt(value, 1, 3600000);
      if (!v) return bad("not a timeout in (0, 3600000] ms");
      params.read_timeout_ms = static_cast<std::int32_t>(*v);
      timeout = true;
    } else {
      std::optional<long> v = HeaderInt(value, 1, 65535);
      if (!v) return bad("not a port");
      const auto port = static_cast<std::uint16_t>(*v);
      if (name == "GRASPD_REVERSE_PORT") {
        params.reverse_port = port;
        reverse = true;
      } else if (name == "GRASPD_TRAJECTORY_PORT") {
        params.trajectory_port = port;
        trajectory = true;
      } else if (name == "GRASPD_SCRIPT_COMMAND_PORT") {
        params.script_command_port = port;
        script_command = true;
      } else {
        return bad("unknown header value");
      }
    }
  }
  if (!(host && reverse && trajectory && script_command && timeout)) {
    return Result<ControlScriptParams>(
        InvalidArgument("script", "the program header lacks a GRASPD_* value"));
  }
  return Result<ControlScriptParams>(params);
}

}  // namespace graspd::ur
