package org.mbcap.control;

import org.mbcap.copter.Copter;

/**
 * What {@code setup} and {@code start} mean on one UAV: the part of the control protocol that
 * differs between a deployment and the simulator. {@link ControlAgent} calls each at most
 * once successfully, on its listener thread; neither may block for long (the acks wait).
 */
public interface Experiment {

    /** Prepares the flight (configuring to ready); refuse with the reason if it cannot. */
    ActionResult setup();

    /** Takes off and starts the mission (ready to flying); refuse with the reason if not. */
    ActionResult start();

    /**
     * Returns the experiment of a UAV whose mission is already loaded in its flight
     * controller: {@code setup} checks there is telemetry and the copter is on the ground;
     * {@code start} sets the planned speed, arms and starts the mission (reference §10: the
     * UAV goes from READY_FOR_TEST to TEST_IN_PROGRESS).
     *
     * @param plannedSpeed the mission's horizontal speed [m/s]
     */
    static Experiment direct(Copter copter, double plannedSpeed) {
        return new Experiment() {
            @Override
            public ActionResult setup() {
                if (copter.telemetry().isEmpty()) {
                    return ActionResult.refused("no telemetry from the flight controller");
                }
                if (copter.telemetry().get().armed()) {
                    return ActionResult.refused("armed already: land and disarm first");
                }
                return ActionResult.done("ready");
            }

            @Override
            public ActionResult start() {
                if (!copter.setSpeed(plannedSpeed)) {
                    return ActionResult.refused("the flight controller refused the speed "
                            + plannedSpeed + " m/s");
                }
                if (!copter.arm()) {
                    return ActionResult.refused("the flight controller refused to arm");
                }
                if (!copter.startMission()) {
                    return ActionResult.refused("the flight controller refused to start the "
                            + "mission");
                }
                return ActionResult.done("started");
            }
        };
    }
}
