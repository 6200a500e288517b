package org.mbcap.sim.e2e;

/**
 * A JVM that makes a {@link TestNetwork}, prints its namespace, veth and bridge, and waits to
 * be killed without closing it: {@link TestNetworkTest} checks that the shutdown hook removes
 * them when it is stopped as a test JVM is on a timeout (SIGTERM).
 */
public final class TestNetworkHookMain {

    private TestNetworkHookMain() {
    }

    /** Makes the network and sleeps. */
    public static void main(String[] args) throws Exception {
        TestNetwork net = TestNetwork.create(1);
        System.out.println(net.namespace(0) + " " + net.veth(0) + " " + net.bridge());
        System.out.flush();
        Thread.sleep(600_000);
    }
}
