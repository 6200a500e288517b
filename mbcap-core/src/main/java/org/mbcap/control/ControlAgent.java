package org.mbcap.control;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.time.InstantSource;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.BooleanSupplier;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.net.Radio;
import org.mbcap.protocol.ProtocolActivity;
import org.mbcap.protocol.ProtocolStatus;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.UavNode;

/**
 * The UAV side of the control protocol (docs/protocol.md): answers the companion's commands
 * for this UAV, each with an ack, and sends its status when asked (every second, by {@link
 * ControlEndpoint}, and at once after a command). A request is executed once: its retries get
 * the same ack again. Commands go through the node's {@link UavNode#override}
 * so the state machine never fights the pilot.
 *
 * <p>It must be given a fleet key, or be explicitly insecure (logged as such): a UAV without a
 * key refuses to start. Thread-safe: datagrams and status requests may come from different
 * threads.
 *
 * <p>On a UAV (the deployment jar), next to its {@code UavNode}:
 * <pre>{@code
 * ControlSocket socket = ControlSocket.open(broadcast, ControlProtocol.DEFAULT_PORT);
 * ControlAgent agent = new ControlAgent(new AgentSetup(id, copter, Optional.of(node), plan,
 *         hooks, false, version),
 *         ControlSecurity.signed(FleetKey.read(keyFile)), socket, clock, InstantSource.system());
 * ControlEndpoint endpoint = ControlEndpoint.start(socket, List.of(agent), clock);
 * // ... fly; endpoint.close() on shutdown
 * }</pre>
 */
public final class ControlAgent {

    private static final System.Logger LOG = System.getLogger(ControlAgent.class.getName());
    private static final int ACKS_REMEMBERED = 64;

    /** Counters of what the agent did, besides its inbox's. */
    public record Stats(long statusSent, long commandsExecuted, long acksSent, long repeats,
            long notForMe, long sendErrors) {
    }

    private enum Phase { CONFIGURING, READY, STARTED }

    private record RequestKey(long commander, long requestId) {
    }

    private final AgentSetup setup;
    private final Radio out;
    private final Clock clock;
    private final InstantSource wall;
    private final ControlCodec codec;
    private final ControlInbox inbox;
    private final MessageCounter counter;
    /** Held while a message takes its counter and goes out, so counters leave in order. */
    private final Object sending = new Object();
    private final Overrides overrides;
    private final String protocolName;
    private final Map<RequestKey, Ack> answered = new LinkedHashMap<>(16, 0.75f, false) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<RequestKey, Ack> eldest) {
            return size() > ACKS_REMEMBERED;
        }
    };

    private Phase phase;
    private volatile boolean everArmed;
    private volatile BooleanSupplier logFailing = () -> false;
    private final AtomicLong statusSent = new AtomicLong();
    private final AtomicLong executed = new AtomicLong();
    private final AtomicLong acksSent = new AtomicLong();
    private final AtomicLong repeats = new AtomicLong();
    private final AtomicLong notForMe = new AtomicLong();
    private final AtomicLong sendErrors = new AtomicLong();

    /**
     * Creates the agent of {@code setup}'s UAV, authenticating as {@code security} says,
     * sending through {@code out}, reading telemetry ages on {@code clock} (the node's clock)
     * and message times on the wall clock {@code wall}.
     */
    public ControlAgent(AgentSetup setup, ControlSecurity security, Radio out, Clock clock,
            InstantSource wall) {
        this.setup = setup;
        this.out = out;
        this.clock = clock;
        this.wall = wall;
        this.codec = new ControlCodec(security);
        this.inbox = new ControlInbox("UAV " + setup.id(), codec, Set.of(MessageType.COMMAND),
                wall);
        this.counter = new MessageCounter(wall);
        this.overrides = new Overrides(setup.copter(), setup.node());
        this.protocolName = WireText.fit(setup.node().map(n -> n.params().name())
                .orElse("none"), StatusReport.MAX_TEXT_BYTES);
        this.phase = setup.started() ? Phase.STARTED : Phase.CONFIGURING;
        setup.copter().addTelemetryListener(t -> {
            if (t.armed()) {
                everArmed = true;
            }
        });
        if (security.isInsecure()) {
            LOG.log(System.Logger.Level.WARNING, "UAV " + setup.id() + ": control protocol "
                    + "INSECURE: any command on the network is obeyed (bench tests only)");
        } else {
            LOG.log(System.Logger.Level.INFO, "UAV " + setup.id() + ": control protocol with "
                    + security.describe());
        }
    }

    /** Returns the UAV id. */
    public long id() {
        return setup.id();
    }

    /** Has the status say whether the UAV's logs fail now, as {@code failing} tells. */
    public void reportLogFailures(BooleanSupplier failing) {
        this.logFailing = failing;
    }

    /** Handles one datagram from the control port: commands for this UAV are executed. */
    public void onDatagram(byte[] data, int offset, int length) {
        Optional<Envelope> e = inbox.accept(data, offset, length);
        if (e.isEmpty() || !(e.get().message() instanceof Command c)) {
            return;
        }
        if (!c.target().includes(setup.id())) {
            notForMe.incrementAndGet();
            return;
        }
        Ack ack;
        boolean changed = false;
        synchronized (this) {
            RequestKey key = new RequestKey(e.get().senderId(), c.requestId());
            ack = answered.get(key);
            if (ack == null) {
                ActionResult r = execute(c.action());
                ack = new Ack(key.commander(), c.requestId(), c.action(), r.outcome(),
                        nodeState(), WireText.fit(r.detail(), Ack.MAX_DETAIL_BYTES));
                answered.put(key, ack);
                executed.incrementAndGet();
                changed = true;
                LOG.log(System.Logger.Level.INFO, "UAV " + setup.id() + ": " + c.action().label()
                        + " from companion " + key.commander() + ": " + r.outcome().name()
                        .toLowerCase(Locale.ROOT) + " (" + r.detail() + ")");
            } else {
                repeats.incrementAndGet();
            }
        }
        if (send(ack)) {
            acksSent.incrementAndGet();
        }
        if (changed) {
            sendStatus();  // let the companion see the effect without waiting a second
        }
    }

    /** Broadcasts the current status. */
    public void sendStatus() {
        if (send(status())) {
            statusSent.incrementAndGet();
        }
    }

    /** Returns the status as it would be sent now. */
    public synchronized StatusReport status() {
        long now = clock.nanoTime();
        Optional<Telemetry> t = setup.copter().telemetry();
        Optional<ProtocolView> protocol = setup.node().map(n -> {
            ProtocolStatus s = n.detector().status();
            return new ProtocolView(n.detector().activity(), s.state(), s.idAvoiding(),
                    s.event() & 0xFFFF);
        });
        int peers = setup.node().map(n -> Math.min(0xFFFF, n.peersHeard(now))).orElse(0);
        return new StatusReport(nodeState(), protocol,
                t.map(Telemetry::mode).orElse(FlightMode.UNKNOWN),
                t.map(Telemetry::armed).orElse(false),
                t.map(Telemetry::position), setup.plane(),
                t.map(Telemetry::groundSpeed).orElse(0.0),
                t.map(Telemetry::battery).orElse(OptionalDouble.empty()),
                peers, Math.min(0xFFFF, t.map(Telemetry::lastReachedSeq).orElse(0)),
                Math.min(0xFFFF_FFFFL, inbox.stats().droppedTotal()),
                WireText.fit(setup.software(), StatusReport.MAX_TEXT_BYTES), protocolName,
                logFailing.getAsBoolean());
    }

    /** Returns where the UAV is in the experiment. */
    public synchronized NodeState nodeState() {
        Optional<Telemetry> t = setup.copter().telemetry();
        long lostAfter = ControlProtocol.LINK_LOST_AFTER.toNanos();
        boolean linkLost = t.isEmpty() ? phase != Phase.CONFIGURING
                : clock.nanoTime() - t.get().timeNanos() > lostAfter;
        if (linkLost) {
            return NodeState.LINK_LOST;
        }
        return switch (phase) {
            case CONFIGURING -> NodeState.CONFIGURING;
            case READY -> NodeState.READY;
            case STARTED -> {
                Telemetry now = t.get();
                if (now.armed() || !everArmed) {
                    yield NodeState.FLYING;  // flying, or about to take off
                }
                yield setup.plan().isFinished(now.lastReachedSeq()) ? NodeState.FINISHED
                        : NodeState.LANDED;
            }
        };
    }

    /** Returns what the inbox accepted, ignored and dropped. */
    public InboxStats inboxStats() {
        return inbox.stats();
    }

    /** Returns the last counter accepted from each commander, to save across a restart. */
    public Map<Long, Long> replaySnapshot() {
        return inbox.replaySnapshot();
    }

    /** Refuses, from now on, the messages a {@link #replaySnapshot()} says were accepted. */
    public void restoreReplayState(Map<Long, Long> counters) {
        inbox.restoreReplayState(counters);
    }

    /** Returns the agent's own counters. */
    public Stats stats() {
        return new Stats(statusSent.get(), executed.get(), acksSent.get(), repeats.get(),
                notForMe.get(), sendErrors.get());
    }

    private ActionResult execute(Action action) {
        long now = clock.nanoTime();
        return switch (action) {
            case SETUP -> setUp();
            case START -> start();
            case HOLD -> overrides.hold(now);
            case RESUME -> overrides.resume(now);
            case LAND -> overrides.land(now);
            case RTL -> overrides.returnToLaunch(now);
            case RECOVER -> overrides.recover(now);
        };
    }

    /**
     * Tells why the experiment cannot (re)start: a land, RTL or recover stopped the protocol
     * for good, so a later setup and start would fly the mission without avoidance (issue 23,
     * attack 6).
     */
    private Optional<String> protocolStopped() {
        boolean stopped = setup.node().map(n -> n.detector().activity()
                == ProtocolActivity.STOPPED).orElse(false);
        return stopped ? Optional.of("the protocol was stopped (land, rtl or recover) and "
                + "never resumes: restart mbcap to fly under MBCAP") : Optional.empty();
    }

    private ActionResult setUp() {
        Optional<String> stopped = protocolStopped();
        if (stopped.isPresent() && phase != Phase.STARTED) {
            return ActionResult.refused(stopped.get());
        }
        return switch (phase) {
            case CONFIGURING -> {
                ActionResult r = setup.hooks().setup();
                if (r.done()) {
                    phase = Phase.READY;
                }
                yield r;
            }
            case READY -> ActionResult.done("set up already");
            case STARTED -> ActionResult.refused("started already");
        };
    }

    private ActionResult start() {
        return switch (phase) {
            case CONFIGURING -> ActionResult.refused("not set up: send setup first");
            case READY -> {
                Optional<String> stopped = protocolStopped();
                if (stopped.isPresent()) {
                    yield ActionResult.refused(stopped.get());
                }
                ActionResult r = setup.hooks().start();
                if (r.done()) {
                    phase = Phase.STARTED;
                }
                yield r;
            }
            case STARTED -> ActionResult.done("started already");
        };
    }

    private boolean send(ControlMessage m) {
        // The counter is taken and the message sent under one lock: the endpoint's thread
        // (acks) and the status timer send concurrently, and a receiver drops any counter not
        // above the last it saw, so an ack numbered before a status but sent after it was lost.
        synchronized (sending) {
            byte[] bytes = codec.encode(new Envelope(setup.id(), counter.next(), wall.millis(),
                    m));
            try {
                out.broadcast(bytes, 0, bytes.length);
                return true;
            } catch (IOException | UncheckedIOException e) {
                sendErrors.incrementAndGet();  // the next status goes out a second later
                return false;
            }
        }
    }
}
