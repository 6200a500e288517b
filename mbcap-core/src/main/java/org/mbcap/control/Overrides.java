package org.mbcap.control;

import java.util.Optional;
import java.util.function.BooleanSupplier;
import org.mbcap.copter.Copter;
import org.mbcap.copter.Telemetry;
import org.mbcap.protocol.ProtocolActivity;
import org.mbcap.runtime.UavNode;

/**
 * The companion's in-flight commands on one UAV (docs/protocol.md, "What each command does"):
 * hold pauses the protocol and brakes; resume gives the copter back to the protocol where it
 * was; land, RTL and recover stop the protocol for good and land, return or hand the sticks to
 * the pilot in LOITER. With a protocol, every command goes through {@link
 * UavNode#override} so no protocol cycle can slip in between. Not thread-safe: the
 * agent serialises calls.
 */
final class Overrides {

    private final Copter copter;
    private final Optional<UavNode> node;
    /** Without a protocol: whether a hold is on (so resume has something to end). */
    private boolean held;

    Overrides(Copter copter, Optional<UavNode> node) {
        this.copter = copter;
        this.node = node;
    }

    ActionResult hold(long now) {
        if (!airborne()) {
            return ActionResult.refused("not flying");
        }
        if (node.isPresent()) {
            ProtocolActivity before = node.get().detector().activity();
            if (!node.get().override(now, ProtocolActivity.PAUSED, "hold", copter::brake)) {
                return ActionResult.refused("the flight controller refused BRAKE");
            }
            return ActionResult.done(before == ProtocolActivity.STOPPED
                    ? "holding in BRAKE; the protocol stays stopped"
                    : "holding in BRAKE; protocol paused");
        }
        if (!copter.brake()) {
            return ActionResult.refused("the flight controller refused BRAKE");
        }
        held = true;
        return ActionResult.done("holding in BRAKE");
    }

    ActionResult resume(long now) {
        if (!airborne()) {
            return ActionResult.refused("not flying");
        }
        if (node.isPresent()) {
            UavNode n = node.get();
            return switch (n.detector().activity()) {
                case ACTIVE -> ActionResult.refused("not on hold");
                case STOPPED -> ActionResult.refused("the protocol was stopped (land, rtl or "
                        + "recover); it does not resume");
                case PAUSED -> n.resumeFromHold(now)
                        ? ActionResult.done("resumed in " + n.detector().state().label())
                        : ActionResult.refused("the flight controller refused the command");
            };
        }
        if (!held) {
            return ActionResult.refused("not on hold");
        }
        if (!copter.resumeMission()) {
            return ActionResult.refused("the flight controller refused AUTO");
        }
        held = false;
        return ActionResult.done("resumed the mission");
    }

    ActionResult land(long now) {
        if (!airborne()) {
            stop(now, "land", () -> true);
            return ActionResult.done("on the ground already");
        }
        return stop(now, "land", copter::land) ? ActionResult.done("landing; protocol stopped")
                : ActionResult.refused("the flight controller refused LAND");
    }

    ActionResult returnToLaunch(long now) {
        if (!airborne()) {
            return ActionResult.refused("not flying");
        }
        return stop(now, "rtl", copter::returnToLaunch)
                ? ActionResult.done("returning to launch; protocol stopped")
                : ActionResult.refused("the flight controller refused RTL");
    }

    ActionResult recover(long now) {
        if (!airborne()) {
            stop(now, "recover", copter::releaseRcOverrides);
            return ActionResult.done("on the ground; protocol stopped");
        }
        boolean[] released = new boolean[1];
        boolean ok = stop(now, "recover", () -> {
            released[0] = copter.releaseRcOverrides();
            return copter.loiter();  // LOITER even if the release failed: the pilot needs it
        });
        if (!ok) {
            return ActionResult.refused("the flight controller refused LOITER");
        }
        return released[0] ? ActionResult.done("LOITER, the pilot has control; protocol stopped")
                : ActionResult.done("LOITER; protocol stopped, but releasing the RC override "
                        + "failed");
    }

    private boolean stop(long now, String name, BooleanSupplier command) {
        held = false;
        if (node.isPresent()) {
            return node.get().override(now, ProtocolActivity.STOPPED, name, command);
        }
        return command.getAsBoolean();
    }

    private boolean airborne() {
        return copter.telemetry().map(Telemetry::armed).orElse(false);
    }
}
