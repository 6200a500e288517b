/**
 * Missions: the immutable {@link org.mbcap.mission.Mission} model and the readers and writers of
 * the files a mission comes in, QGroundControl text ({@code QGC WPL 110}), QGroundControl
 * {@code .plan} JSON and Google Earth KML (reference §9.1, §9.2).
 *
 * <p>The readers enforce the mission rules of reference §9.1 (a take-off first, waypoints in the
 * middle, LAND or RTL only last) and report every rejection as a
 * {@link org.mbcap.mission.MissionFormatException} naming the file and line, so a bad mission
 * fails before a UAV is set up rather than in flight. The paper predicts a UAV's path from its
 * mission (§4.4), which is why waypoints are the only commands accepted in the middle.
 */
package org.mbcap.mission;
