"""A scripted flight controller made of pymavlink, which nobody on this project wrote.

It behaves as mavlink-notes section 2 says ArduCopter does, as far as MavlinkCopter and the
deployment jar need it:
  * a 1 Hz HEARTBEAT: MAV_TYPE_QUADROTOR, MAV_AUTOPILOT_ARDUPILOTMEGA, ArduCopter custom modes;
  * no telemetry until asked: SET_MESSAGE_INTERVAL (COMMAND_LONG 511) and REQUEST_DATA_STREAM
    (POSITION, EXTENDED_STATUS) turn GLOBAL_POSITION_INT, GPS_RAW_INT, SYS_STATUS and
    MISSION_CURRENT on; HOME_POSITION on GET_HOME_POSITION / REQUEST_MESSAGE;
  * mission upload answered with MISSION_REQUEST (not MISSION_REQUEST_INT), with ArduPilot's
    1 s re-request and 8 s give-up; download answers both request kinds with MISSION_ITEM_INT;
  * SET_MODE and DO_SET_MODE change custom_mode; commands get COMMAND_ACK;
  * a booting ArduCopter's ways (arducopter-measured.md section 7): arming refused with
    "PreArm: ..." STATUSTEXTs while it starts up, EKF_STATUS_REPORT and SYSTEM_TIME in the
    EXTRA3 stream, its clock (time_boot_ms) running --clock-rate times the wall like a sped-up
    SITL; DO_CHANGE_SPEED refused outside AUTO, GUIDED and RTL, as ArduCopter 4.x does;
  * a crude flight: NAV_TAKEOFF in GUIDED climbs at 3 m/s, AUTO reaches one item a second
    and lands after a final LAND or RTL, LAND descends and disarms on the ground.

Driven by lines on stdin (one command a line):
  silent SECONDS   send nothing at all (no heartbeat, no telemetry) for that long
  reach SEQ        report MISSION_ITEM_REACHED SEQ and MISSION_CURRENT SEQ+1
  garbage N        write N random bytes (not MAVLink) between frames
  drop SEQ         ignore the first MISSION_ITEM_INT with that seq (forces a re-request)
  prearm N TEXT    refuse the next N arms (COMMAND_ACK FAILED) with STATUSTEXT TEXT
  ekf FLAGS        send EKF_STATUS_REPORT with these flags (decimal) from now on
  refuse-speed     refuse every DO_CHANGE_SPEED
  fly ALT MODE     be armed and flying ALT m above home in custom mode MODE
  reboot           reboot: silent 1.5 s, then the clock from 0, disarmed, STABILIZE, on the
                   ground, no streams
  quit             exit
Reports one event a line on stdout, flushed, e.g. "EVENT ready", "EVENT uploaded 5 ...".
"""
import argparse
import json
import os
import random
import sys
import threading
import time

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

MODES = {0: "STABILIZE", 3: "AUTO", 4: "GUIDED", 5: "LOITER", 6: "RTL", 9: "LAND", 17: "BRAKE"}


def say(*words):
    sys.stdout.write("EVENT " + " ".join(str(w) for w in words) + "\n")
    sys.stdout.flush()


class Vehicle:
    def __init__(self, conn, home):
        self.conn = conn
        self.mav = conn.mav
        self.lat, self.lon, self.alt = home
        self.custom_mode = 0
        self.armed = False
        self.intervals = {}  # message id -> seconds
        self.next_due = {}
        self.silent_until = 0.0
        self.next_heartbeat = 0.0
        self.mission = []  # MISSION_ITEM_INT messages as dicts
        self.upload = None
        self.drop = set()
        self.current = 0
        self.lock = threading.Lock()
        self.gcs_seen = False
        self.started = time.monotonic()
        self.clock_rate = 1.0
        self.rel_alt = 0.0
        self.vz = 0.0
        self.target_alt = None
        self.refuse_arms = 0
        self.refusal_text = ""
        self.ekf_flags = None
        self.refuse_speed = False
        self.next_item_at = None
        self.landing = False
        self.landed_at = None
        self.last_step = time.monotonic()

    # ---- sending -------------------------------------------------------------------------
    def silent(self):
        return time.monotonic() < self.silent_until

    def heartbeat(self):
        base = mavutil.mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED \
            | mavutil.mavlink.MAV_MODE_FLAG_STABILIZE_ENABLED \
            | mavutil.mavlink.MAV_MODE_FLAG_MANUAL_INPUT_ENABLED
        if self.armed:
            base |= mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED
        state = mavutil.mavlink.MAV_STATE_ACTIVE if self.armed \
            else mavutil.mavlink.MAV_STATE_STANDBY
        self.mav.heartbeat_send(mavutil.mavlink.MAV_TYPE_QUADROTOR,
                                mavutil.mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA, base,
                                self.custom_mode, state)

    def boot_ms(self):
        return int((time.monotonic() - self.started) * 1000 * self.clock_rate) & 0xFFFFFFFF

    def send_message(self, msg_id):
        m = mavutil.mavlink
        if msg_id == m.MAVLINK_MSG_ID_GLOBAL_POSITION_INT:
            self.mav.global_position_int_send(self.boot_ms(), int(self.lat * 1e7),
                                              int(self.lon * 1e7),
                                              int((self.alt + self.rel_alt) * 1000),
                                              int(self.rel_alt * 1000), 0, 0,
                                              int(self.vz * 100), 65535)
        elif msg_id == m.MAVLINK_MSG_ID_GPS_RAW_INT:
            self.mav.gps_raw_int_send(int(time.time() * 1e6), 3, int(self.lat * 1e7),
                                      int(self.lon * 1e7), int(self.alt * 1000), 80, 120, 0,
                                      65535, 12)
        elif msg_id == m.MAVLINK_MSG_ID_SYS_STATUS:
            self.mav.sys_status_send(0, 0, 0, 200, 12600, 150, 87, 0, 0, 0, 0, 0, 0)
        elif msg_id == m.MAVLINK_MSG_ID_MISSION_CURRENT:
            self.mav.mission_current_send(self.current)
        elif msg_id == m.MAVLINK_MSG_ID_SYSTEM_TIME:
            self.mav.system_time_send(int(time.time() * 1e6), self.boot_ms())
        elif msg_id == m.MAVLINK_MSG_ID_EKF_STATUS_REPORT:
            if self.ekf_flags is not None:
                self.mav.ekf_status_report_send(self.ekf_flags, 0.1, 0.1, 0.1, 0.1, 0.0)
        elif msg_id == m.MAVLINK_MSG_ID_HOME_POSITION:
            self.mav.home_position_send(int(self.lat * 1e7), int(self.lon * 1e7),
                                        int(self.alt * 1000), 0, 0, 0, [1, 0, 0, 0], 0, 0, 0)

    def ack(self, command, result=0):
        self.mav.command_ack_send(command, result)

    # ---- receiving -----------------------------------------------------------------------
    def handle(self, msg):
        t = msg.get_type()
        if t == "BAD_DATA":
            return
        if t == "HEARTBEAT":
            if not self.gcs_seen:
                self.gcs_seen = True
                say("gcs_heartbeat", msg.get_srcSystem(), msg.type)
            return
        if t == "COMMAND_LONG":
            self.command(msg)
        elif t == "SET_MODE":
            self.set_mode(msg.custom_mode)
        elif t == "REQUEST_DATA_STREAM":
            say("data_stream", msg.req_stream_id, msg.req_message_rate, msg.start_stop)
            rate = msg.req_message_rate if msg.start_stop else 0
            ids = {6: [33], 2: [1, 24, 42], 12: [2, 193]}.get(msg.req_stream_id, [])
            for i in ids:
                self.set_interval(i, 1.0 / rate if rate > 0 else None)
        elif t == "MISSION_COUNT":
            self.upload = {"count": msg.count, "items": [None] * msg.count, "plain": 0,
                           "ints": 0, "rerequests": 0, "started": time.monotonic(),
                           "gcs": (msg.get_srcSystem(), msg.get_srcComponent())}
            say("upload_count", msg.count)
            self.request_next(time.monotonic())
        elif t == "MISSION_ITEM_INT":
            self.item(msg)
        elif t == "MISSION_ITEM":
            say("float_item", msg.seq)  # MavlinkCopter must never send these
        elif t == "MISSION_REQUEST_LIST":
            say("download_list")
            self.mav.mission_count_send(msg.get_srcSystem(), msg.get_srcComponent(),
                                        len(self.mission), 0)
        elif t in ("MISSION_REQUEST_INT", "MISSION_REQUEST"):
            if 0 <= msg.seq < len(self.mission):
                d = self.mission[msg.seq]
                self.mav.mission_item_int_send(msg.get_srcSystem(), msg.get_srcComponent(),
                                               msg.seq, d["frame"], d["command"], 0, 1,
                                               d["param1"], d["param2"], d["param3"],
                                               d["param4"], d["x"], d["y"], d["z"], 0)
        elif t == "MISSION_ACK":
            say("gcs_mission_ack", msg.type)

    def command(self, msg):
        c = msg.command
        m = mavutil.mavlink
        if c == m.MAV_CMD_SET_MESSAGE_INTERVAL:
            msg_id, us = int(msg.param1), msg.param2
            say("interval", msg_id, int(us))
            self.set_interval(msg_id, us / 1e6 if us > 0 else None)
            self.ack(c)
        elif c == m.MAV_CMD_REQUEST_MESSAGE:
            self.ack(c)
            self.send_message(int(msg.param1))
        elif c == m.MAV_CMD_GET_HOME_POSITION:
            self.ack(c)
            self.send_message(m.MAVLINK_MSG_ID_HOME_POSITION)
        elif c == m.MAV_CMD_DO_SET_MODE:
            self.set_mode(int(msg.param2))
            self.ack(c)
        elif c == m.MAV_CMD_COMPONENT_ARM_DISARM:
            if msg.param1 == 1 and self.refuse_arms > 0:
                self.refuse_arms -= 1
                self.mav.statustext_send(mavutil.mavlink.MAV_SEVERITY_CRITICAL,
                                         self.refusal_text.encode()[:50])
                say("arm_refused", self.refuse_arms)
                self.ack(c, mavutil.mavlink.MAV_RESULT_FAILED)
                return
            self.armed = msg.param1 == 1
            say("armed", self.armed, "alt", round(self.rel_alt, 1))
            self.ack(c)
        elif c == m.MAV_CMD_NAV_TAKEOFF:
            if self.armed and self.custom_mode == 4 and self.rel_alt < 1:
                self.target_alt = msg.param7
                say("takeoff", msg.param7)
                self.ack(c)
            else:
                say("takeoff_refused")
                self.ack(c, mavutil.mavlink.MAV_RESULT_FAILED)
        elif c == m.MAV_CMD_DO_CHANGE_SPEED:
            ok = not self.refuse_speed and self.custom_mode in (3, 4, 6)
            result = 0 if ok else mavutil.mavlink.MAV_RESULT_FAILED
            say("speed", msg.param2, result, MODES.get(self.custom_mode, self.custom_mode))
            self.ack(c, result)
        else:
            say("command", c)
            self.ack(c)

    def set_mode(self, custom_mode):
        if custom_mode == 3 and self.custom_mode != 3:
            self.next_item_at = time.monotonic() + 1.0
            self.current = max(self.current, 1)
        self.custom_mode = custom_mode
        say("mode", MODES.get(custom_mode, custom_mode))

    def set_interval(self, msg_id, seconds):
        if seconds is None:
            self.intervals.pop(msg_id, None)
        else:
            self.intervals[msg_id] = seconds
            self.next_due.setdefault(msg_id, time.monotonic())

    def request_next(self, now):
        u = self.upload
        seq = u["items"].index(None)
        # ArduCopter 4.x asks with MISSION_REQUEST, not MISSION_REQUEST_INT (notes section 2).
        self.mav.mission_request_send(u["gcs"][0], u["gcs"][1], seq, 0)
        u["plain"] += 1
        u["asked"] = (seq, now)

    def item(self, msg):
        u = self.upload
        if u is None or msg.seq >= u["count"]:
            return
        if msg.seq in self.drop:
            self.drop.discard(msg.seq)
            say("dropped_item", msg.seq)
            return
        u["items"][msg.seq] = {"seq": msg.seq, "frame": msg.frame, "command": msg.command,
                               "param1": msg.param1, "param2": msg.param2,
                               "param3": msg.param3, "param4": msg.param4, "x": msg.x,
                               "y": msg.y, "z": msg.z}
        if None in u["items"]:
            self.request_next(time.monotonic())
            return
        self.mission = u["items"]
        self.mav.mission_ack_send(u["gcs"][0], u["gcs"][1],
                                  mavutil.mavlink.MAV_MISSION_ACCEPTED, 0)
        say("uploaded", u["count"], "plain_requests", u["plain"], "int_requests", u["ints"],
            "rerequests", u["rerequests"], json.dumps(self.mission, separators=(",", ":")))
        self.upload = None

    # ---- the crude flight -----------------------------------------------------------------
    def fly(self, now):
        dt = now - self.last_step
        self.last_step = now
        self.vz = 0.0
        if not self.armed:
            return
        if self.custom_mode == 4 and self.target_alt is not None:
            step = min(3.0 * dt, abs(self.target_alt - self.rel_alt))
            sign = 1 if self.target_alt > self.rel_alt else -1
            self.rel_alt += sign * step
            self.vz = -sign * 3.0 if step > 0 else 0.0
        if self.custom_mode == 3 and self.mission and not self.landing \
                and self.next_item_at is not None and now >= self.next_item_at:
            self.next_item_at = now + 1.0
            seq = self.current
            if seq < len(self.mission):
                self.mav.mission_item_reached_send(seq)
                say("reached", seq)
                self.current = seq + 1
                self.mav.mission_current_send(min(self.current, len(self.mission) - 1))
                if seq == len(self.mission) - 1 and self.mission[seq]["command"] in (20, 21):
                    self.landing = True
        if self.custom_mode == 9 or self.landing:
            self.rel_alt = max(0.0, self.rel_alt - 3.0 * dt)
            self.vz = 3.0 if self.rel_alt > 0 else 0.0
            if self.rel_alt == 0:
                if self.landed_at is None:
                    self.landed_at = now
                elif now - self.landed_at > 1.0:
                    self.armed = False
                    self.landing = False
                    self.target_alt = None
                    say("landed_disarmed")

    def reboot(self):
        self.silent_until = time.monotonic() + 1.5
        self.started = time.monotonic() + 1.5
        self.armed = False
        self.custom_mode = 0
        self.rel_alt = 0.0
        self.target_alt = None
        self.landing = False
        self.intervals.clear()
        self.next_due.clear()
        say("rebooted")

    # ---- the loop ------------------------------------------------------------------------
    def tick(self, now):
        self.fly(now)
        if now >= self.next_heartbeat:
            self.next_heartbeat = now + 1.0
            self.heartbeat()
        for msg_id, period in list(self.intervals.items()):
            if now >= self.next_due.get(msg_id, now):
                self.next_due[msg_id] = now + period
                self.send_message(msg_id)
        u = self.upload
        if u is not None:
            seq, asked = u["asked"]
            if now - u["started"] > 8.0:
                say("upload_timeout")
                self.mav.mission_ack_send(u["gcs"][0], u["gcs"][1],
                                          mavutil.mavlink.MAV_MISSION_OPERATION_CANCELLED, 0)
                self.upload = None
            elif now - asked > 1.0:  # ArduPilot re-requests an item after 1 s
                u["rerequests"] += 1
                self.request_next(now)

    def run(self):
        say("ready")
        while True:
            with self.lock:
                while True:
                    msg = self.conn.recv_match(blocking=False)
                    if msg is None:
                        break
                    if not self.silent():
                        self.handle(msg)
                if not self.silent():
                    self.tick(time.monotonic())
            time.sleep(0.01)

    def on_line(self, line):
        words = line.split()
        if not words:
            return
        with self.lock:
            if words[0] == "silent":
                self.silent_until = time.monotonic() + float(words[1])
                say("silent", words[1])
            elif words[0] == "reach":
                seq = int(words[1])
                self.mav.mission_item_reached_send(seq)
                self.current = seq + 1
                self.mav.mission_current_send(self.current)
                say("reached", seq)
            elif words[0] == "garbage":
                junk = bytes(random.randrange(256) for _ in range(int(words[1])))
                junk = junk.replace(b"\xfd", b"\x00").replace(b"\xfe", b"\x00")
                self.conn.write(junk)
                say("garbage", len(junk))
            elif words[0] == "drop":
                self.drop.add(int(words[1]))
            elif words[0] == "prearm":
                self.refuse_arms = int(words[1])
                self.refusal_text = " ".join(words[2:])
                say("prearm", self.refuse_arms)
            elif words[0] == "ekf":
                self.ekf_flags = int(words[1])
                say("ekf", self.ekf_flags)
            elif words[0] == "refuse-speed":
                self.refuse_speed = True
                say("refusing_speed")
            elif words[0] == "fly":
                self.armed = True
                self.rel_alt = float(words[1])
                self.custom_mode = int(words[2])
                say("flying", self.rel_alt, self.custom_mode)
            elif words[0] == "reboot":
                self.reboot()
            elif words[0] == "quit":
                os._exit(0)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--connect", required=True,
                   help="pymavlink connection: tcpin:HOST:PORT, udpin:HOST:PORT, udpout:..., "
                        "or a serial device")
    p.add_argument("--baud", type=int, default=57600)
    p.add_argument("--home", default="39.482,-0.346,20.0")
    p.add_argument("--clock-rate", type=float, default=1.0,
                   help="time_boot_ms runs this many times the wall (a sped-up SITL)")
    a = p.parse_args()
    home = tuple(float(v) for v in a.home.split(","))
    conn = mavutil.mavlink_connection(a.connect, baud=a.baud, source_system=1,
                                      source_component=1, dialect="ardupilotmega",
                                      autoreconnect=True)
    conn.mav.srcSystem = 1
    conn.mav.srcComponent = 1
    v = Vehicle(conn, home)
    v.clock_rate = a.clock_rate

    def read_stdin():
        for line in sys.stdin:
            v.on_line(line.strip())
        os._exit(0)  # the test went away

    threading.Thread(target=read_stdin, daemon=True).start()
    v.run()


if __name__ == "__main__":
    main()
