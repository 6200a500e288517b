package org.mbcap.uav;

import java.nio.file.Path;
import java.util.List;
import org.mbcap.mission.Mission;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.uav.mavlink.LinkSpec;

/**
 * Everything a deployment needs, checked by the command line before anything is opened.
 *
 * @param fc the flight controller's link
 * @param missionFile the mission file, for logs
 * @param mission the mission read from it
 * @param beacons where beacons are broadcast
 * @param uavId the UAV id (the largest MAC unless given)
 * @param idSource how the id was chosen ("mac" or "option")
 * @param params the protocol's parameters
 * @param logDir the folder for run.json, events.jsonl and path.csv
 * @param config the settings from {@code --config}
 * @param autostart whether to take off as soon as the set-up is done
 * @param commandLine the arguments, for run.json
 */
public record DeploymentSettings(LinkSpec fc, Path missionFile, Mission mission,
        BeaconTarget beacons, long uavId, String idSource, MbcapParams params, Path logDir,
        UavConfig config, boolean autostart, List<String> commandLine) {

    /** Copies the command line. */
    public DeploymentSettings {
        commandLine = List.copyOf(commandLine);
    }
}
