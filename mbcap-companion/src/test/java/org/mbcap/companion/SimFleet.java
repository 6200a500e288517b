package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.DatagramSocket;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.mbcap.sim.cli.Main;
import picocli.CommandLine;

/**
 * A real-time simulation of the test fleet ({@code mbcap-sim run --realtime --udp}) flying
 * in-process on its own threads, answering the control protocol on a free UDP port of the
 * loopback network, exactly as a user starts it.
 */
final class SimFleet implements AutoCloseable {

    /** The three-UAV scenario: 1 and 3 meet face to face, 2 flies alone. */
    static final String THREE = "src/test/resources/scenarios/companion-three.json";

    /** How the run ended. */
    record Ended(int code, String out, String err) {
    }

    private final int port;
    private final CompletableFuture<Ended> run;

    private SimFleet(int port, CompletableFuture<Ended> run) {
        this.port = port;
        this.run = run;
    }

    /** Starts the scenario with the fleet key {@code key}, plus {@code extra} options. */
    static SimFleet start(Path key, Path out, String... extra) throws Exception {
        int port;
        try (DatagramSocket s = new DatagramSocket(0)) {
            port = s.getLocalPort();
        }
        List<String> args = new ArrayList<>(List.of("run", THREE, "--realtime", "--udp",
                "--fleet-key", key.toString(), "--control-port", String.valueOf(port),
                "--no-report", "--out", out.toString()));
        args.addAll(Arrays.asList(extra));
        CompletableFuture<Ended> run = CompletableFuture.supplyAsync(() -> {
            CommandLine cmd = Main.commandLine();
            StringWriter o = new StringWriter();
            StringWriter e = new StringWriter();
            cmd.setOut(new PrintWriter(o, true));
            cmd.setErr(new PrintWriter(e, true));
            int code = cmd.execute(args.toArray(String[]::new));
            return new Ended(code, o.toString(), e.toString());
        });
        return new SimFleet(port, run);
    }

    /** Returns the control port the UAVs answer on. */
    int port() {
        return port;
    }

    /**
     * Returns the last status of each of the three UAVs, by id, as {@code status --json} with
     * fleet key {@code key} heard them. A listen of 1.3 s hears each UAV's status (one a
     * second) with little slack, so a window that missed one on a loaded host is listened
     * again, up to five times.
     */
    Map<Long, JsonNode> statuses(Path key) {
        Map<Long, JsonNode> byId = new HashMap<>();
        for (int i = 0; i < 5 && byId.size() < 3; i++) {
            Cli.Result r = Cli.run("status", "--json", "--listen", "1.3", "--fleet-key",
                    key.toString(), "--port", String.valueOf(port));
            assertThat(r.code()).as(r.toString()).isEqualTo(ExitCodes.OK);
            byId.clear();
            r.json().get("uavs").forEach(u -> byId.put(u.get("id").asLong(), u));
        }
        assertThat(byId).as("statuses heard").containsOnlyKeys(1L, 2L, 3L);
        return byId;
    }

    /** Tells whether the run is still flying. */
    boolean running() {
        return !run.isDone();
    }

    /** Waits for the run to end. */
    Ended await(long seconds) throws Exception {
        return run.get(seconds, TimeUnit.SECONDS);
    }

    @Override
    public void close() throws Exception {
        if (!run.isDone()) {
            try {
                run.get(90, TimeUnit.SECONDS);
            } catch (java.util.concurrent.TimeoutException e) {
                throw new AssertionError("the simulation did not end", e);
            }
        }
    }
}
