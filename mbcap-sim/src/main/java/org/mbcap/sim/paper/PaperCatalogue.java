package org.mbcap.sim.paper;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Function;

/** What `paper` can reproduce, by name, in the paper's order. */
public final class PaperCatalogue {

    private static final Map<String, Function<PaperContext, Section>> ALL =
            new LinkedHashMap<>();

    static {
        ALL.put("fig4", BrakeFigure::fig4);
        ALL.put("fig5a", EncounterFigures::fig5a);
        ALL.put("fig5b", EncounterFigures::fig5b);
        ALL.put("fig6", EncounterFigures::fig6);
        ALL.put("fig7", PredictionFigures::fig7);
        ALL.put("fig8", PredictionFigures::fig8);
        ALL.put("table1", OverheadTables::table1);
        ALL.put("table2", OverheadTables::table2);
        ALL.put("table4", FleetTables::table4);
        ALL.put("table5", FleetTables::table5);
        ALL.put("fig16", FleetTables::fig16);
        ALL.put("fig17", FleetTables::fig17);
        ALL.put("fig18", FleetTables::fig18and19);
    }

    private PaperCatalogue() {
    }

    /** Returns the section keys, in the paper's order. */
    public static List<String> keys() {
        return List.copyOf(ALL.keySet());
    }

    /**
     * Returns the section keys that {@code what} names: a key, an alias the paper uses
     * (fig5a, fig19, ...) or "all"; empty if it names nothing.
     */
    public static List<String> resolve(String what) {
        String w = what.toLowerCase(Locale.ROOT);
        return switch (w) {
            case "all" -> keys();
            case "fig5" -> List.of("fig5a", "fig5b");
            case "fig7a", "fig7b" -> List.of("fig7");
            case "fig16a", "fig16b" -> List.of("fig16");
            case "fig19" -> List.of("fig18");
            default -> ALL.containsKey(w) ? List.of(w) : List.of();
        };
    }

    static Section produce(String key, PaperContext ctx) {
        return ALL.get(key).apply(ctx);
    }
}
