package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The namespaces of the end-to-end tests are real (ip netns, veth, a bridge), are what they
 * say, and are gone afterwards: after a test that fails inside their scope, and after a run
 * that died without cleaning up.
 */
class TestNetworkTest {

    @Test
    void aFailureInsideItsScopeStillKillsTheProcessesAndRemovesTheNamespacesAndLinks(
            @TempDir Path dir) throws Exception {
        List<String> names = new ArrayList<>();
        List<Process> started = new ArrayList<>();
        assertThatThrownBy(() -> {
            try (TestNetwork net = TestNetwork.create(2)) {
                names.addAll(net.namespaces());
                names.addAll(List.of(net.veth(0), net.veth(1), net.bridge()));
                started.add(net.start(1, List.of("sleep", "600"), dir.resolve("sleep.out")));
                assertThat(TestNetwork.namespaceList()).containsAll(net.namespaces());
                assertThat(TestNetwork.links()).contains(net.bridge(), net.veth(0),
                        net.veth(1));
                // Each namespace is a host of its own: lo and eth0 with its address and MAC.
                String eth0 = net.exec(1, "ip", "-4", "-o", "addr", "show", "dev", "eth0");
                assertThat(eth0).contains("inet " + net.address(1) + "/24 brd "
                        + net.broadcastAddress());
                assertThat(net.exec(1, "ip", "-o", "link", "show"))
                        .contains("lo:", "eth0@", TestNetwork.mac(1))
                        .doesNotContain(net.bridge(), net.veth(0));
                assertThat(net.address(0)).endsWith(".1");
                assertThat(net.bridgeAddress()).endsWith(".254");
                throw new IllegalStateException("the test failed here");
            }
        }).hasMessage("the test failed here");

        assertThat(started.get(0).waitFor(1, TimeUnit.SECONDS)).as("killed").isTrue();
        assertThat(TestNetwork.namespaceList()).doesNotContainAnyElementsOf(names);
        assertThat(TestNetwork.links()).doesNotContainAnyElementsOf(names);
    }

    @Test
    void aJvmStoppedWithoutClosingItStillRemovesItsNetworkOnTheWayOut() throws Exception {
        Process jvm = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin",
                "java").toString(), "-cp", System.getProperty("java.class.path"),
                TestNetworkHookMain.class.getName()).redirectErrorStream(true).start();
        // A child that hangs before printing would block readLine forever: killed after 60 s,
        // its output ends and the test fails instead of the build hanging.
        CompletableFuture.delayedExecutor(60, TimeUnit.SECONDS).execute(jvm::destroyForcibly);
        try (BufferedReader out = new BufferedReader(new InputStreamReader(
                jvm.getInputStream(), StandardCharsets.UTF_8))) {
            String line = out.readLine();
            assertThat(line).as("the child's network").isNotNull();
            List<String> names = List.of(line.trim().split(" "));
            assertThat(names).hasSize(3);
            assertThat(TestNetwork.namespaceList()).contains(names.get(0));
            assertThat(TestNetwork.links()).contains(names.get(1), names.get(2));

            jvm.destroy();  // SIGTERM, as surefire stops a test JVM that overran
            assertThat(jvm.waitFor(30, TimeUnit.SECONDS)).as("the child exits").isTrue();
            assertThat(TestNetwork.namespaceList()).doesNotContain(names.get(0));
            assertThat(TestNetwork.links()).doesNotContainAnyElementsOf(names);
        } finally {
            jvm.destroyForcibly();
        }
    }

    @Test
    void aLaterRunRemovesWhatARunWhoseJvmDiedLeftBehindAndNothingOfALiveOne()
            throws Exception {
        Process gone = new ProcessBuilder("true").start();
        gone.waitFor();
        long dead = gone.pid();
        String ns = "mbns" + dead + "-1-1";
        String bridge = "mbbr" + dead + "-1";
        String veth = "mbv" + dead + "-1-1";
        TestNetwork.ip("netns", "add", ns);
        TestNetwork.ip("link", "add", bridge, "type", "bridge");
        TestNetwork.ip("link", "add", veth, "type", "veth", "peer", "name", "eth0", "netns", ns);
        // The jar a killed test left running in its namespace.
        Process orphan = new ProcessBuilder("ip", "netns", "exec", ns, "sleep", "600").start();
        try (TestNetwork live = TestNetwork.create(1)) {
            try (TestNetwork later = TestNetwork.create(1)) {
                assertThat(TestNetwork.namespaceList()).doesNotContain(ns)
                        .contains(live.namespace(0), later.namespace(0));
                assertThat(TestNetwork.links()).doesNotContain(bridge, veth)
                        .contains(live.bridge(), later.bridge());
                assertThat(orphan.waitFor(5, TimeUnit.SECONDS)).as("orphan killed").isTrue();
                assertThat(later.bridgeAddress()).isNotEqualTo(live.bridgeAddress());
            }
        } finally {
            orphan.destroyForcibly();
        }
    }
}
