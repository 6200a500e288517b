/**
 * One UAV's MBCAP, running: {@link org.mbcap.runtime.UavNode} wires the three tasks of paper
 * §4.1 ({@link org.mbcap.runtime.Listener}, {@link org.mbcap.runtime.Beaconing}, {@link
 * org.mbcap.runtime.CollisionDetector}, which applies the commands of {@code
 * org.mbcap.protocol}'s steps to the copter) to a copter and a radio. The same node runs under
 * the simulator's fast-time engine, stepped by events, and on {@link
 * org.mbcap.runtime.ThreadedRunner}'s three threads in the deployment jar and real-time runs.
 */
package org.mbcap.runtime;
