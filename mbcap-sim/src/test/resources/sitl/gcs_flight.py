"""A ground station written with pymavlink, flying one virtual copter served by mbcap-sim sitl.

Usage: gcs_flight.py PORT SPEEDUP

Connects to tcp:127.0.0.1:PORT and does what a GCS does with ArduCopter (mavlink-notes 2):
heartbeat and mode decoded, no telemetry before asking, streams requested with
REQUEST_DATA_STREAM and SET_MESSAGE_INTERVAL and received at the asked rate (in vehicle time,
from time_boot_ms), WPNAV_SPEED read and set, a take-off plus 4-waypoint plus LAND mission
uploaded answering MISSION_REQUEST and downloaded back identical, GUIDED, arm, take-off, AUTO,
every MISSION_ITEM_REACHED and "Reached command #N" seen, landed and disarmed at the end.

Every check that fails raises; the last line printed is "RESULT ok" with the figures, so the
Java test can both trust the exit code and report the numbers.
"""
import os
import sys
import time

os.environ["MAVLINK20"] = "1"
from pymavlink import mavutil  # noqa: E402

PORT = int(sys.argv[1])
SPEEDUP = float(sys.argv[2])
SYSID = 1
ALT = 10.0
NEW_SPEED_CMS = 500.0          # WPNAV_SPEED set by PARAM_SET: 5 m/s instead of 10 m/s
LEG = 0.0006                   # degrees of latitude/longitude, about 67 m / 54 m at CMAC

master = mavutil.mavlink_connection("tcp:127.0.0.1:%d" % PORT, source_system=255,
                                    source_component=190, autoreconnect=False)
mav = master.mav
figures = {}


def fail(why):
    raise SystemExit("FAIL " + why)


def wall(vehicle_seconds):
    """Wall-clock seconds for a span of vehicle time, with a generous margin."""
    return 5.0 + 3.0 * vehicle_seconds / SPEEDUP


def recv(types, timeout, cond=None):
    """The next message of one of types (satisfying cond) within timeout wall seconds."""
    end = time.time() + timeout
    while time.time() < end:
        m = master.recv_match(type=types, blocking=True, timeout=max(0.05, end - time.time()))
        if m is None:
            continue
        if m.get_type() == "BAD_DATA":
            continue
        if cond is None or cond(m):
            return m
    fail("no %s within %.1f s" % (types, timeout))


def heartbeat(cond=None, timeout=None):
    return recv("HEARTBEAT", timeout or wall(3),
                lambda m: m.get_srcSystem() == SYSID and (cond is None or cond(m)))


def command(cmd, *params, expect=mavutil.mavlink.MAV_RESULT_ACCEPTED):
    p = list(params) + [0] * (7 - len(params))
    mav.command_long_send(SYSID, 1, cmd, 0, *p)
    ack = recv("COMMAND_ACK", wall(2), lambda m: m.command == cmd)
    if ack.result != expect:
        fail("command %d: result %d, expected %d" % (cmd, ack.result, expect))
    return ack


# ---- 1. heartbeat, identity and mode -------------------------------------------------------
hb = master.wait_heartbeat(timeout=10)
if hb is None:
    fail("no heartbeat")
if hb.type != mavutil.mavlink.MAV_TYPE_QUADROTOR or \
        hb.autopilot != mavutil.mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA:
    fail("heartbeat type %d autopilot %d" % (hb.type, hb.autopilot))
if master.flightmode != "STABILIZE" or hb.base_mode != 81 or hb.system_status != 3:
    fail("boot heartbeat: mode %s base_mode %d status %d"
         % (master.flightmode, hb.base_mode, hb.system_status))
if hb.get_srcSystem() != SYSID or hb.get_srcComponent() != 1:
    fail("ids %d/%d" % (hb.get_srcSystem(), hb.get_srcComponent()))
figures["mode_at_boot"] = master.flightmode

# ---- 2. nothing but heartbeats (and texts) before asking -----------------------------------
seen = set()
end = time.time() + wall(3) - 5.0
beats = 0
while time.time() < end or beats < 3:
    m = master.recv_match(blocking=True, timeout=1)
    if m is None:
        continue
    seen.add(m.get_type())
    if m.get_type() == "HEARTBEAT":
        beats += 1
unasked = seen - {"HEARTBEAT", "STATUSTEXT", "BAD_DATA", "AUTOPILOT_VERSION"}
if unasked:
    fail("sent before any request: %s" % sorted(unasked))

# ---- 3. streams: REQUEST_DATA_STREAM ALL 4 Hz, then GLOBAL_POSITION_INT at 10 Hz -----------
mav.request_data_stream_send(SYSID, 1, mavutil.mavlink.MAV_DATA_STREAM_ALL, 4, 1)
command(mavutil.mavlink.MAV_CMD_SET_MESSAGE_INTERVAL,
        mavutil.mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, 100000)
wanted = ["GLOBAL_POSITION_INT", "LOCAL_POSITION_NED", "VFR_HUD", "ATTITUDE", "SYS_STATUS",
          "GPS_RAW_INT", "MISSION_CURRENT"]
boot_ms = {t: [] for t in wanted}
window_end = None
while True:
    m = recv(wanted + ["HEARTBEAT"], wall(4))
    t = m.get_type()
    if t == "HEARTBEAT":
        continue
    if t in ("GLOBAL_POSITION_INT", "ATTITUDE", "LOCAL_POSITION_NED"):
        if window_end is None:
            window_end = m.time_boot_ms + 4000
        if m.time_boot_ms > window_end:
            break
    boot_ms[t].append(getattr(m, "time_boot_ms", None))
missing = [t for t in wanted if not boot_ms[t]]
if missing:
    fail("streams never received: %s" % missing)


def rate(t):
    ms = [x for x in boot_ms[t] if x is not None]
    return (len(ms) - 1) * 1000.0 / (ms[-1] - ms[0])


figures["hz_global_position_int"] = round(rate("GLOBAL_POSITION_INT"), 2)
figures["hz_attitude"] = round(rate("ATTITUDE"), 2)
if not 9.0 <= figures["hz_global_position_int"] <= 11.0:
    fail("GLOBAL_POSITION_INT at %.2f Hz, asked 10" % figures["hz_global_position_int"])
if not 3.5 <= figures["hz_attitude"] <= 4.5:
    fail("ATTITUDE at %.2f Hz, asked 4" % figures["hz_attitude"])
gps = recv("GPS_RAW_INT", wall(2))
if gps.fix_type < 3 or gps.satellites_visible < 6:
    fail("GPS fix %d sats %d" % (gps.fix_type, gps.satellites_visible))

# ---- 4. parameters: read WPNAV_SPEED, set it to 5 m/s ---------------------------------------
mav.param_request_read_send(SYSID, 1, b"WPNAV_SPEED", -1)
pv = recv("PARAM_VALUE", wall(2), lambda m: m.param_id == "WPNAV_SPEED")
if abs(pv.param_value - 1000) > 0.01:
    fail("WPNAV_SPEED default %.1f, ArduCopter 4.x has 1000" % pv.param_value)
mav.param_set_send(SYSID, 1, b"WPNAV_SPEED", NEW_SPEED_CMS,
                   mavutil.mavlink.MAV_PARAM_TYPE_REAL32)
pv = recv("PARAM_VALUE", wall(2), lambda m: m.param_id == "WPNAV_SPEED")
if abs(pv.param_value - NEW_SPEED_CMS) > 0.01:
    fail("WPNAV_SPEED after PARAM_SET: %.1f" % pv.param_value)
figures["wpnav_speed"] = pv.param_value

# ---- 5. mission upload, answering MISSION_REQUEST ------------------------------------------
home = recv("GLOBAL_POSITION_INT", wall(2))
lat0, lon0 = home.lat, home.lon
G = mavutil.mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT
WP = mavutil.mavlink.MAV_CMD_NAV_WAYPOINT
d = int(LEG * 1e7)
items = [
    (mavutil.mavlink.MAV_FRAME_GLOBAL, WP, 0, 0, 0, 0, lat0, lon0, 0),    # 0: home
    (G, mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, ALT),      # 1
    (G, WP, 0, 0, 0, 0, lat0 + d, lon0, ALT),                             # 2
    (G, WP, 0, 0, 0, 0, lat0 + d, lon0 + d, ALT),                         # 3
    (G, WP, 0, 0, 0, 0, lat0, lon0 + d, ALT),                             # 4
    (G, WP, 0, 0, 0, 0, lat0, lon0 + d // 2, ALT),                        # 5
    (G, mavutil.mavlink.MAV_CMD_NAV_LAND, 0, 0, 0, 0, 0, 0, 0),           # 6: land where it is
]
mav.mission_count_send(SYSID, 1, len(items), mavutil.mavlink.MAV_MISSION_TYPE_MISSION)
asked = []
while True:
    m = recv(["MISSION_REQUEST", "MISSION_REQUEST_INT", "MISSION_ACK"], wall(2))
    if m.get_type() == "MISSION_ACK":
        if m.type != mavutil.mavlink.MAV_MISSION_ACCEPTED:
            fail("upload refused: %d" % m.type)
        break
    if m.get_type() == "MISSION_REQUEST_INT":
        fail("ArduCopter requests with MISSION_REQUEST, not _INT")
    asked.append(m.seq)
    f, c, p1, p2, p3, p4, x, y, z = items[m.seq]
    mav.mission_item_int_send(SYSID, 1, m.seq, f, c, 0, 1, p1, p2, p3, p4, x, y, z,
                              mavutil.mavlink.MAV_MISSION_TYPE_MISSION)
if asked != list(range(len(items))):
    fail("items requested %s" % asked)

# ---- 6. download it back --------------------------------------------------------------------
mav.mission_request_list_send(SYSID, 1, mavutil.mavlink.MAV_MISSION_TYPE_MISSION)
count = recv("MISSION_COUNT", wall(2)).count
if count != len(items):
    fail("downloaded count %d" % count)
for seq in range(1, count):
    mav.mission_request_int_send(SYSID, 1, seq, mavutil.mavlink.MAV_MISSION_TYPE_MISSION)
    it = recv("MISSION_ITEM_INT", wall(2), lambda m, s=seq: m.seq == s)
    got = (it.frame, it.command, it.param1, it.param2, it.param3, it.param4, it.x, it.y, it.z)
    want = items[seq]
    if want[1] == mavutil.mavlink.MAV_CMD_NAV_LAND:
        # AP_Mission keeps LAND's param4 (yaw direction) as one bit and downloads it as +-1.
        want = want[:5] + (1,) + want[6:]
    if got != want:
        fail("item %d downloaded as %s, uploaded %s" % (seq, got, items[seq]))
mav.mission_ack_send(SYSID, 1, mavutil.mavlink.MAV_MISSION_ACCEPTED)
figures["mission_items"] = count

# ---- 7. GUIDED, arm, take off ----------------------------------------------------------------
master.set_mode("GUIDED")          # COMMAND_LONG DO_SET_MODE
recv("COMMAND_ACK", wall(2), lambda m: m.command == mavutil.mavlink.MAV_CMD_DO_SET_MODE
     and m.result == 0)
heartbeat(lambda m: m.custom_mode == 4)
command(mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, ALT,
        expect=mavutil.mavlink.MAV_RESULT_FAILED)                  # not armed yet
command(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1)
hb = heartbeat(lambda m: m.base_mode & mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
if hb.base_mode != 217:
    fail("armed GUIDED base_mode %d" % hb.base_mode)
command(mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, ALT)
recv("GLOBAL_POSITION_INT", wall(20), lambda m: m.relative_alt > (ALT - 0.5) * 1000)
heartbeat(lambda m: m.system_status == mavutil.mavlink.MAV_STATE_ACTIVE)

# ---- 8. AUTO: every item reached, then landed and disarmed -------------------------------------
master.set_mode("AUTO")
recv("COMMAND_ACK", wall(2), lambda m: m.command == mavutil.mavlink.MAV_CMD_DO_SET_MODE
     and m.result == 0)
reached = []
texts = []
max_speed = 0.0
landed = False
end = time.time() + wall(400)
while time.time() < end:
    m = master.recv_match(type=["MISSION_ITEM_REACHED", "STATUSTEXT", "VFR_HUD", "HEARTBEAT"],
                          blocking=True, timeout=1)
    if m is None:
        continue
    t = m.get_type()
    if t == "MISSION_ITEM_REACHED":
        reached.append(m.seq)
    elif t == "STATUSTEXT" and m.text.startswith("Reached command #"):
        texts.append(int(m.text.split("#")[1]))
    elif t == "VFR_HUD" and 3 <= len(reached) <= 4:
        max_speed = max(max_speed, m.groundspeed)    # on the long legs 2->3 and 3->4
    elif t == "HEARTBEAT" and m.get_srcSystem() == SYSID and reached and \
            not m.base_mode & mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED:
        landed = True
        break
if not landed:
    fail("not landed and disarmed; reached %s" % reached)
if reached != [1, 2, 3, 4, 5, 6]:
    fail("MISSION_ITEM_REACHED %s" % reached)
if texts != reached:
    fail("'Reached command #N' texts %s" % texts)
pos = recv("GLOBAL_POSITION_INT", wall(2))
if abs(pos.relative_alt) > 300:
    fail("disarmed at %.2f m above home" % (pos.relative_alt / 1000.0))
if not 4.5 <= max_speed <= 5.3:
    fail("ground speed peaked at %.2f m/s with WPNAV_SPEED %d cm/s" % (max_speed, NEW_SPEED_CMS))
figures["reached"] = ",".join(str(s) for s in reached)
figures["max_groundspeed"] = round(max_speed, 2)
figures["landed_alt_m"] = round(pos.relative_alt / 1000.0, 2)
master.close()
print("RESULT ok " + " ".join("%s=%s" % kv for kv in sorted(figures.items())))
