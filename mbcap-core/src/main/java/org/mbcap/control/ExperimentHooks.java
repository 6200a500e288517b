package org.mbcap.control;

/**
 * What {@code setup} and {@code start} mean on one UAV: the hooks by which the control
 * protocol's experiment (ArduSim's word for one flight of the fleet, which the companion sets
 * up and starts) reaches the UAV, the part of the protocol that differs between a deployment
 * and the simulator. {@link ControlAgent} calls each at most once successfully, on its
 * listener thread; neither may block for long (the acks wait).
 */
public interface ExperimentHooks {

    /** Prepares the flight (configuring to ready); refuse with the reason if it cannot. */
    ActionResult setup();

    /** Takes off and starts the mission (ready to flying); refuse with the reason if not. */
    ActionResult start();
}
