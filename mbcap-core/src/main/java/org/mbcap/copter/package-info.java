/**
 * The {@link org.mbcap.copter.Copter} interface the protocol drives, with its {@link
 * org.mbcap.copter.Telemetry} snapshot and ArduCopter's {@link org.mbcap.copter.FlightMode}s.
 */
package org.mbcap.copter;
