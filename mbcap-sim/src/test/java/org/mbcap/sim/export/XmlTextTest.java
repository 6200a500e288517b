package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class XmlTextTest {

    @Test
    void escapesTheFiveMarkupCharacters() {
        assertThat(XmlText.escape("a<b>&\"c\"'d'")).isEqualTo(
                "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
    }

    @Test
    void replacesWhatXmlForbidsAndKeepsWhatItAllows() {
        String text = "ok\tline\n\u0001bell\u0007 \uD83D\uDE81 lone\uD800 \uFFFF";

        assertThat(XmlText.clean(text)).isEqualTo(
                "ok\tline\n\uFFFDbell\uFFFD \uD83D\uDE81 lone\uFFFD \uFFFD");
        assertThat(XmlText.clean("plain")).isSameAs("plain");
    }
}
