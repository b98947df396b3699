import info.monitorenter.gui.chart.Chart2D;
import info.monitorenter.gui.chart.ITrace2D;
import java.awt.Component;
import java.awt.Container;
import java.awt.Frame;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.awt.event.InputEvent;
import java.io.File;
import java.lang.reflect.Field;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Predicate;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JTable;
import javax.swing.SwingUtilities;

/**
 * lcm-spy driven as a user drives it, on the display it is given (tools/spy_screenshot.py runs it
 * on Xvfb): starts {@code lcm.spy.Spy} with the same arguments, double-clicks a channel's row,
 * clicks a field's sparkline in the message viewer (which opens lcm-spy's jchart2d chart), lets
 * the chart fill for a while, optionally saves a capture of the screen, and prints
 * {@code chart open} when the chart is shown, then {@code chart FIELD points N title T} (the
 * points of the chart's trace and the chart window's title). Any exception on any thread
 * is printed ({@code exception in THREAD: ...}) and ends it with status 1; a step that does not
 * happen in time ends it with status 3.
 *
 * <p>Usage: {@code SpyChart --channel NAME --field NAME [--seconds S] [--png FILE] --lcm-url=URL}
 */
public class SpyChart {
    static void fail(int status, String what) {
        System.out.println("failed: " + what);
        System.out.flush();
        System.exit(status);
    }

    static <T> T onEdt(Callable<T> task) throws Exception {
        AtomicReference<T> result = new AtomicReference<>();
        AtomicReference<Exception> error = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                result.set(task.call());
            } catch (Exception e) {
                error.set(e);
            }
        });
        if (error.get() != null) throw error.get();
        return result.get();
    }

    /** Polls {@code probe} on the Swing thread until it gives a value (not null). */
    static <T> T waitFor(String what, double seconds, Callable<T> probe) throws Exception {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (System.nanoTime() < end) {
            T value = onEdt(probe);
            if (value != null) return value;
            Thread.sleep(100);
        }
        fail(3, what + " within " + seconds + " s");
        return null;
    }

    static JFrame frame(Predicate<JFrame> which) {
        for (Frame f : Frame.getFrames())
            if (f instanceof JFrame && f.isShowing() && which.test((JFrame) f)) return (JFrame) f;
        return null;
    }

    static Component find(Component c, Predicate<Component> which) {
        if (which.test(c)) return c;
        if (c instanceof Container)
            for (Component child : ((Container) c).getComponents()) {
                Component found = find(child, which);
                if (found != null) return found;
            }
        return null;
    }

    static Object field(Object o, String name) throws Exception {
        Field f = o.getClass().getDeclaredField(name);
        f.setAccessible(true);
        return f.get(o);
    }

    static void click(Robot robot, Point p, int count) {
        robot.mouseMove(p.x, p.y);
        for (int i = 0; i < count; i++) {
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        }
    }

    public static void main(String[] args) throws Exception {
        String channel = null, field = null, png = null;
        double seconds = 2.0;
        java.util.ArrayList<String> spyArgs = new java.util.ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--channel": channel = args[++i]; break;
                case "--field": field = args[++i]; break;
                case "--png": png = args[++i]; break;
                case "--seconds": seconds = Double.parseDouble(args[++i]); break;
                default: spyArgs.add(args[i]);
            }
        }
        if (channel == null || field == null) fail(2, "usage: SpyChart --channel NAME --field NAME [--seconds S] [--png FILE] --lcm-url=URL");
        Thread.setDefaultUncaughtExceptionHandler((thread, e) -> {
            System.out.println("exception in " + thread.getName() + ": " + e);
            e.printStackTrace(System.out);
            System.out.flush();
            System.exit(1);
        });
        JFrame.setDefaultLookAndFeelDecorated(true);  // title bars without a window manager
        lcm.spy.Spy.main(spyArgs.toArray(new String[0]));
        Robot robot = new Robot();
        robot.setAutoDelay(40);
        final String ch = channel, fd = field;

        // The channel list: wait for the channel's row, then double-click it (lcm-spy opens its viewer).
        // The table is sorted by channel name and gains a row whenever a new channel first speaks, so a
        // row can move between reading its place and the click landing: the click is repeated at the
        // row's new place until the channel's own viewer is showing.
        JFrame spy = waitFor("the lcm-spy window", 20, () -> frame(f -> f.getTitle().startsWith("LCM Spy")));
        onEdt(() -> { spy.setBounds(0, 0, 860, 300); return null; });
        JTable table = (JTable) waitFor("the channel table", 5, () -> find(spy.getContentPane(), c -> c instanceof JTable));
        JFrame viewer = null;
        for (int attempt = 1; viewer == null; attempt++) {
            Point row = waitFor("a message on " + ch, 20, () -> {
                for (int r = 0; r < table.getRowCount(); r++)
                    if (ch.equals(table.getValueAt(r, 0)) && !"".equals(String.valueOf(table.getValueAt(r, 1)))) {
                        Rectangle cell = table.getCellRect(r, 0, true);
                        Point p = table.getLocationOnScreen();
                        return new Point(p.x + cell.x + cell.width / 2, p.y + cell.y + cell.height / 2);
                    }
                return null;
            });
            click(robot, row, 2);
            long end = System.nanoTime() + 3_000_000_000L;
            while (viewer == null && System.nanoTime() < end) {
                viewer = onEdt(() -> frame(f -> f.getTitle().equals(ch)));
                if (viewer == null) Thread.sleep(100);
            }
            if (viewer == null && attempt == 5) fail(3, "the viewer of " + ch + " after " + attempt + " double-clicks");
            if (viewer == null) {  // a click that landed on another row opened that channel's viewer: close it
                System.out.println("no viewer of " + ch + " after double-click " + attempt + ": again");
                onEdt(() -> {
                    for (Frame f : Frame.getFrames())
                        if (f != spy && f.isShowing()) f.dispose();
                    return null;
                });
            }
        }
        final JFrame shownViewer = viewer;
        onEdt(() -> { shownViewer.setBounds(0, 310, 860, 690); return null; });
        JComponent panel = (JComponent) waitFor("the message panel", 5,
                () -> find(shownViewer.getContentPane(), c -> c.getClass().getName().equals("lcm.spy.ObjectPanel")));
        Point spark = waitFor("the sparkline of " + fd, 10, () -> {
            for (Object section : (List<?>) field(panel, "sections")) {
                Object data = ((Map<?, ?>) field(section, "sparklines")).get(fd);
                if (data == null) continue;
                int ymin = (Integer) field(data, "ymin"), ymax = (Integer) field(data, "ymax");
                int xmin = (Integer) field(data, "xmin"), xmax = (Integer) field(data, "xmax");
                if (ymax <= ymin) return null;  // not drawn yet
                Rectangle box = new Rectangle(xmin, ymin, Math.max(1, xmax - xmin), ymax - ymin);
                panel.scrollRectToVisible(box);
                if (!((List<?>) field(panel, "visibleSparklines")).contains(data)) return null;
                if (!panel.getVisibleRect().contains(box)) return null;
                Point p = panel.getLocationOnScreen();
                return new Point(p.x + (xmin + xmax) / 2, p.y + (ymin + ymax) / 2);
            }
            return null;
        });
        Thread.sleep(300);  // the panel repaints after the scroll; then its sparklines' positions hold
        click(robot, spark, 1);

        // The chart lcm-spy opened (its ZoomableChartScrollWheel, a jchart2d Chart2D, in a new frame).
        JFrame chartFrame = waitFor("the chart of " + fd, 10, () -> frame(f -> find(f.getContentPane(),
                c -> c.getClass().getName().equals("lcm.spy.ZoomableChartScrollWheel")) != null));
        Chart2D chart = (Chart2D) onEdt(() -> find(chartFrame.getContentPane(), c -> c instanceof Chart2D));
        onEdt(() -> { chartFrame.setBounds(870, 0, 730, 1000); return null; });
        System.out.println("chart open");
        System.out.flush();
        Thread.sleep((long) (seconds * 1000));
        int points = onEdt(() -> {
            int n = 0;
            for (ITrace2D trace : chart.getTraces())
                if (trace.getName() != null && trace.getName().contains(fd)) n = Math.max(n, trace.getSize());
            return n;
        });
        if (png != null) {
            Thread.sleep(300);
            Rectangle screen = new Rectangle(Toolkit.getDefaultToolkit().getScreenSize());
            ImageIO.write(robot.createScreenCapture(screen), "png", new File(png));
        }
        System.out.println("chart " + fd + " points " + points + " title " + chartFrame.getTitle());
        System.out.flush();
        System.exit(0);
    }
}
