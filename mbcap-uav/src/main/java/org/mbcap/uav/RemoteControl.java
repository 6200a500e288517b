package org.mbcap.uav;

/**
 * The seam where a ground-side control channel plugs into a deployment: the companion's
 * ControlAgent (mbcap-core {@code control/}, issue 6) is meant to be opened here, given the
 * {@link DeploymentController} to start, hold, land or bring the UAV home, and closed when the
 * flight ends. {@link Deployment} opens exactly one, in one place ({@code openRemoteControl}).
 * Until the agent exists the deployment uses {@link #NONE} and {@code --autostart}.
 */
public interface RemoteControl extends AutoCloseable {

    /** No remote control: the UAV starts only with {@code --autostart}. */
    RemoteControl NONE = new RemoteControl() {
        @Override
        public String describe() {
            return "none (--autostart starts the flight)";
        }

        @Override
        public void close() {
        }
    };

    /** Says what listens for commands, for the status line and the log. */
    String describe();

    /** Stops listening; must not throw. */
    @Override
    void close();
}
