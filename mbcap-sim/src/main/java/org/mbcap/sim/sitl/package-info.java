/**
 * Virtual copters behind MAVLink, the way ArduPilot's SITL serves them: {@code mbcap-sim sitl}
 * puts the simulator's {@link org.mbcap.sim.copter.VirtualCopter} on TCP port 5760 + 10·i,
 * MAVLink2, sysid i + 1, compid 1, answering as ArduCopter 4.x does (mavlink-notes §2 and
 * recommendation 3), so a ground station or {@code MavlinkCopter} cannot tell it from SITL for
 * what MBCAP uses.
 *
 * <p>Who does what: {@link org.mbcap.sim.sitl.SitlServer} owns the sockets and the one
 * scheduler thread that steps the physics and the telemetry; a {@link
 * org.mbcap.sim.sitl.MavlinkSession} per connection reads, dispatches and writes; {@link
 * org.mbcap.sim.sitl.SitlCopter} is the vehicle (model, mode rules, parameters, mission), with
 * the pure pieces beside it: {@link org.mbcap.sim.sitl.MissionProtocol} (the upload/download
 * state machine with ArduPilot's 1 s re-request and 8 s timeout), {@link
 * org.mbcap.sim.sitl.StreamScheduler} (REQUEST_DATA_STREAM and SET_MESSAGE_INTERVAL), {@link
 * org.mbcap.sim.sitl.ModeRules}, {@link org.mbcap.sim.sitl.ParameterTable}, {@link
 * org.mbcap.sim.sitl.MissionItemCodec} (what AP_Mission stores of an item) and {@link
 * org.mbcap.sim.sitl.TelemetryMessages}.
 *
 * <p>Time: the vehicle runs on its own clock, the wall clock times {@code --speedup}, as SITL
 * does; stream rates, heartbeats, mission re-requests and timeouts are all in vehicle time.
 */
package org.mbcap.sim.sitl;
