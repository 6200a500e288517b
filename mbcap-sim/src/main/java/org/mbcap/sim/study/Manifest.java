package org.mbcap.sim.study;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Objects;
import java.util.Optional;

/**
 * A record folder's {@code study.json}: which study its records belong to and which build
 * flies it. Every shard of a study writes the same manifest; a merge or a status reads it to
 * rebuild the study.
 *
 * @param study the study's definition
 * @param scope the study's record scope
 * @param build the build that flies the study ({@link BuildId})
 * @param runs how many runs the study has
 */
public record Manifest(StudyDefinition study, String scope, String build, int runs) {

    /** Checks the parts. */
    public Manifest {
        Objects.requireNonNull(study, "study");
        Objects.requireNonNull(scope, "scope");
        Objects.requireNonNull(build, "build");
    }

    /** Returns the manifest of {@code s} flown by this build. */
    public static Manifest of(Study s, int runs) {
        return new Manifest(s.definition(), s.recordScope(), BuildId.current(), runs);
    }

    /** Tells whether {@code other} is the same study flown by the same build. */
    public boolean sameAs(Manifest other) {
        return study.sameStudy(other.study) && scope.equals(other.scope)
                && build.equals(other.build);
    }

    JsonNode toJson() {
        ObjectNode o = ResultJson.object();
        o.put("kind", study.kind());
        o.set("arguments", study.arguments());
        o.put("title", study.title());
        o.put("scope", scope);
        o.put("build", build);
        o.put("runs", runs);
        return o;
    }

    static Optional<Manifest> fromJson(JsonNode o) {
        if (!o.isObject() || !o.path("kind").isTextual() || !o.path("arguments").isObject()
                || !o.path("title").isTextual() || !o.path("scope").isTextual()
                || !o.path("build").isTextual() || !o.path("runs").canConvertToInt()) {
            return Optional.empty();
        }
        try {
            return Optional.of(new Manifest(new StudyDefinition(o.get("kind").asText(),
                    (ObjectNode) o.get("arguments"), o.get("title").asText()),
                    o.get("scope").asText(), o.get("build").asText(), o.get("runs").asInt()));
        } catch (IllegalArgumentException e) {
            return Optional.empty();
        }
    }
}
