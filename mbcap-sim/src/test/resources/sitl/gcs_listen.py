"""pymavlink as the ground station of a live fleet (issue 22): listens on UDP like
QGroundControl or `mavproxy.py --master=udp:127.0.0.1:PORT`, and prints one line per message of
interest, stamped with the wall time of its arrival:

  HB t sysid compid type custom_mode base_mode
  POS t sysid compid lat lon alt_msl
  ADSB t sysid compid icao lat lon alt_msl heading_cdeg hor_velocity_cms flags callsign
  TEXT t sysid compid severity text
  PARAM t sysid compid param_id value

On a HEARTBEAT from an autopilot (component 1) it asks that system for WPNAV_SPEED
(PARAM_REQUEST_READ), at most once a second until it answered, to see whether parameter reads
reach the autopilot.

Usage: gcs_listen.py PORT MAX_SECONDS [QUIET_SECONDS]; it ends MAX_SECONDS after the start,
or QUIET_SECONDS (default 3) after the last message once something was heard.
"""
import sys
import time

from pymavlink import mavutil

port = int(sys.argv[1])
max_seconds = float(sys.argv[2])
quiet = float(sys.argv[3]) if len(sys.argv) > 3 else 3.0

m = mavutil.mavlink_connection("udpin:127.0.0.1:%d" % port, source_system=255,
                               source_component=190, dialect="ardupilotmega")
print("READY", flush=True)
start = time.time()
last = None
asked = {}
answered = set()
while time.time() - start < max_seconds:
    msg = m.recv_match(blocking=True, timeout=0.2)
    now = time.time()
    if msg is None:
        if last is not None and now - last > quiet:
            break
        continue
    t = msg.get_type()
    if t == "BAD_DATA":
        continue
    last = now
    s, c = msg.get_srcSystem(), msg.get_srcComponent()
    if t == "HEARTBEAT":
        print("HB %.4f %d %d %d %d %d" % (now, s, c, msg.type, msg.custom_mode, msg.base_mode))
        if c == 1 and s not in answered and now - asked.get(s, 0) > 1:
            asked[s] = now
            m.mav.param_request_read_send(s, 1, b"WPNAV_SPEED", -1)
    elif t == "GLOBAL_POSITION_INT":
        print("POS %.4f %d %d %.7f %.7f %.3f" % (now, s, c, msg.lat / 1e7, msg.lon / 1e7,
                                                msg.alt / 1000.0))
    elif t == "ADSB_VEHICLE":
        print("ADSB %.4f %d %d %d %.7f %.7f %.3f %d %d %d %s" % (
            now, s, c, msg.ICAO_address, msg.lat / 1e7, msg.lon / 1e7, msg.altitude / 1000.0,
            msg.heading, msg.hor_velocity, msg.flags, msg.callsign))
    elif t == "STATUSTEXT":
        print("TEXT %.4f %d %d %d %s" % (now, s, c, msg.severity, msg.text))
    elif t == "PARAM_VALUE":
        answered.add(s)
        print("PARAM %.4f %d %d %s %s" % (now, s, c, msg.param_id, msg.param_value))
    sys.stdout.flush()
print("END", flush=True)
