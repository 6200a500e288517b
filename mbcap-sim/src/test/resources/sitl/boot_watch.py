"""Watches a copter boot the way the ArduCopter measurements did (arducopter-measured.md 7).

pymavlink, which nobody on this project wrote, connects over TCP as a ground station
(255/190), asks for streams with REQUEST_DATA_STREAM only (POSITION 20 Hz, EXTENDED_STATUS 2 Hz,
EXTRA3 2 Hz), switches to GUIDED and tries to arm once a second from the first heartbeat, as
the measurement did, and notes when each step of the start-up came. It also asks what differs
between versions: SET_MODE (acknowledged? an extra heartbeat at once?), MAV_CMD_DO_SET_MODE, SET_MESSAGE_INTERVAL,
REQUEST_MESSAGE and GET_HOME_POSITION (before and after home). Times are seconds after the
TCP connect, in vehicle time (wall time times --speedup).

Prints one line, "RESULT {json}", and exits 0; exits 1 if the copter never armed.
"""
import argparse
import json
import os
import sys
import time

from pymavlink import mavutil

p = argparse.ArgumentParser()
p.add_argument("--port", type=int, required=True)
p.add_argument("--speedup", type=float, default=1.0)
p.add_argument("--timeout", type=float, default=90.0, help="vehicle seconds")
p.add_argument("--mavlink2", action="store_true", help="send MAVLink2 (as mbcap does)")
a = p.parse_args()
if a.mavlink2:
    os.environ["MAVLINK20"] = "1"

m = mavutil.mavlink_connection("tcp:127.0.0.1:%d" % a.port, source_system=255,
                               source_component=190, dialect="ardupilotmega")
t0 = time.monotonic()


def now():
    return (time.monotonic() - t0) * a.speedup


ML = mavutil.mavlink
out = {"versions": [], "prearm": [], "refusals": 0, "gaps": [], "acks": {}}
first = {}
last_hb = None
next_arm = None
asked = False
armed_at = None
sent_set_mode = None


def note(key):
    if key not in first:
        first[key] = round(now(), 2)


def ack_result(cmd, result):
    out["acks"].setdefault(str(cmd), []).append(int(result))


while now() < a.timeout:
    msg = m.recv_match(blocking=True, timeout=0.05)
    t = now()
    if msg is not None and msg.get_type() != "BAD_DATA":
        buf = msg.get_msgbuf()
        version = 1 if buf and buf[0] == 0xFE else 2
        if version not in out["versions"]:
            out["versions"].append(version)
        kind = msg.get_type()
        if kind == "HEARTBEAT" and msg.get_srcSystem() != 255:
            note("first_heartbeat")
            if last_hb is not None and t - last_hb > 1.5:
                out["gaps"].append([round(last_hb, 2), round(t - last_hb, 2)])
            if len(out.setdefault("heartbeats", [])) < 8:
                out["heartbeats"].append([round(t, 3), msg.custom_mode])
            if last_hb is not None:
                shortest = out.get("shortest_heartbeat_interval", 99)
                out["shortest_heartbeat_interval"] = round(min(shortest, t - last_hb), 3)
            last_hb = t
            if msg.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED and armed_at is None:
                armed_at = t
            if sent_set_mode is not None and msg.custom_mode == 4:
                out["set_mode_to_heartbeat"] = round(t - sent_set_mode, 3)
                sent_set_mode = None
        elif kind == "GPS_RAW_INT" and msg.fix_type >= 3:
            note("gps_3d_fix")
        elif kind == "GLOBAL_POSITION_INT" and (msg.lat != 0 or msg.lon != 0):
            note("position")
        elif kind == "HOME_POSITION":
            note("home_position")
        elif kind == "EKF_STATUS_REPORT" and msg.flags & 16 and not msg.flags & 128:
            note("ekf_pos_horiz_abs")
        elif kind == "STATUSTEXT":
            text = msg.text
            if "using GPS" in text:
                note("ekf_using_gps")
            if text.startswith("PreArm:") and text not in out["prearm"]:
                out["prearm"].append(text)
        elif kind == "COMMAND_ACK":
            ack_result(msg.command, msg.result)
            if msg.command == ML.MAV_CMD_COMPONENT_ARM_DISARM:
                if msg.result == 0:
                    note("first_accepted_arm")
                    break
                out["refusals"] += 1
    if "first_heartbeat" in first and not asked:
        asked = True
        target = (1, 1)
        for stream, rate in ((ML.MAV_DATA_STREAM_POSITION, 20),
                             (ML.MAV_DATA_STREAM_EXTENDED_STATUS, 2),
                             (ML.MAV_DATA_STREAM_EXTRA3, 2)):
            m.mav.request_data_stream_send(1, 1, stream, rate, 1)
        m.mav.command_long_send(1, 1, ML.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                                ML.MAVLINK_MSG_ID_SYS_STATUS, 1000000, 0, 0, 0, 0, 0)
        m.mav.command_long_send(1, 1, ML.MAV_CMD_REQUEST_MESSAGE, 0,
                                ML.MAVLINK_MSG_ID_AUTOPILOT_VERSION, 0, 0, 0, 0, 0, 0)
        m.mav.command_long_send(1, 1, ML.MAV_CMD_DO_SET_MODE, 0, 1, 4, 0, 0, 0, 0, 0)
        m.mav.set_mode_send(1, ML.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 4)
        sent_set_mode = t
        next_arm = t + 1.0
    if next_arm is not None and t >= next_arm:
        next_arm = t + 1.0
        m.mav.heartbeat_send(ML.MAV_TYPE_GCS, ML.MAV_AUTOPILOT_INVALID, 0, 0, 0)
        m.mav.command_long_send(1, 1, ML.MAV_CMD_GET_HOME_POSITION, 0, 0, 0, 0, 0, 0, 0, 0)
        m.mav.command_long_send(1, 1, ML.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0,
                                0)

out.update(first)
print("RESULT " + json.dumps(out, sort_keys=True))
sys.exit(0 if "first_accepted_arm" in first else 1)
