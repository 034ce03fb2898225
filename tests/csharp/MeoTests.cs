// The C# binding (bindings/csharp) on a real clip, under Mono: load, arrays in and out, a plain-
// language edit and a program in a session, errors as MeoException with meo's message, and handle
// release. Run by tests/csharp/run_csharp_test.sh (ctest csharp_binding).
using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;
using Meo;

static class MeoTests
{
    static int failures = 0;

    static void Check(bool ok, string what)
    {
        if (!ok)
        {
            Console.WriteLine("FAILED: " + what);
            ++failures;
        }
    }

    static MeoException Throws(Action action, string what)
    {
        try
        {
            action();
        }
        catch (MeoException e)
        {
            return e;
        }
        catch (Exception e)
        {
            Check(false, what + ": threw " + e.GetType().Name + " (" + e.Message + "), not MeoException");
            return null;
        }
        Check(false, what + ": no MeoException");
        return null;
    }

    static void ThrowsDisposed(Action action, string what)
    {
        try { action(); }
        catch (ObjectDisposedException) { return; }
        catch (Exception e) { Check(false, what + ": threw " + e.GetType().Name + ", not ObjectDisposedException"); return; }
        Check(false, what + ": no ObjectDisposedException");
    }

    static double MaxDiff(double[] a, double[] b, int from, int to)
    {
        double d = 0;
        for (int i = from; i < to; ++i) d = Math.Max(d, Math.Abs(a[i] - b[i]));
        return d;
    }

    static int IndexOf(string[] names, string name)
    {
        return Array.IndexOf(names, name);
    }

    static int Main()
    {
        string mocap = Environment.GetEnvironmentVariable("MEO_MOCAP_DIR");
        if (string.IsNullOrEmpty(mocap)) { Console.WriteLine("MEO_MOCAP_DIR is not set"); return 1; }
        string clipPath = Path.Combine(mocap, "cmu-cc/007_01.bvh");

        Check(Library.Version == Library.BindingVersion, "version " + Library.Version);
        Library.EnsureCompatible();

        // ---- A real clip: loaded, inspected.
        Motion clip = Motion.Load(clipPath);
        Check(clip.FrameCount == 157, "frame count " + clip.FrameCount);
        Check(clip.Fps == 60, "fps " + clip.Fps);
        string[] names = clip.JointNames;
        int[] parents = clip.Parents;
        Check(names.Length == clip.JointCount && names[0] == "RL_BoneRoot", "joint names " + names.Length + " " + names[0]);
        Check(parents[0] == -1 && parents[1] == 0, "parents");
        int leftFoot = IndexOf(names, "CC_Base_L_Foot");
        Check(leftFoot > 0, "CC_Base_L_Foot is a joint");
        double[] positions = clip.JointPositions();
        int jc = clip.JointCount, fc = clip.FrameCount;
        Check(positions.Length == fc * jc * 3, "positions length");

        // ---- The same motion rebuilt in memory from its arrays: the same world positions.
        double[] offsets = clip.RestOffsets();
        double[] rotations = clip.LocalRotations();
        double[] roots = clip.RootTranslations();
        using (Motion copy = Motion.Create(names, parents, offsets, clip.Fps, fc, rotations, roots))
        {
            Check(copy.FrameCount == fc && copy.JointCount == jc, "copy shape");
            double d = MaxDiff(copy.JointPositions(), positions, 0, positions.Length);
            Check(d < 1e-9, "copy positions differ by " + d + " m");
            double r = MaxDiff(copy.LocalRotations(10, 5), clip.LocalRotations(10, 5), 0, 5 * jc * 4);
            Check(r < 1e-12, "copy rotations of frames 10-14 differ by " + r);
            // Through BVH text and back.
            using (Motion back = Motion.FromBvh(copy.ToBvh(), "copy.bvh", 0, copy.UnitScale))
                Check(MaxDiff(back.JointPositions(), positions, 0, positions.Length) < 1e-4, "BVH text round trip");
        }

        // ---- A hand-made chain: the quaternion convention (x, y, z, w), local, after the offset.
        double s = Math.Sqrt(0.5);
        using (Motion chain = Motion.Create(new[] { "root", "arm", "arm_End" }, new[] { -1, 0, 1 },
                                            new double[] { 0, 0, 0, 0, 0.5, 0, 0, 0.25, 0 }, 30, 2,
                                            new double[] { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,  // frame 0: identity
                                                           0, 0, s, s, 0, 0, 0, 1, 0, 0, 0, 1 }, // frame 1: root 90 deg about +Z
                                            new double[] { 0, 1, 0, 0, 1, 0 }))
        {
            double[] p = chain.JointPositions();
            Check(Math.Abs(p[7] - 1.75) < 1e-9, "frame 0: the end at y = 1.75, got " + p[7]);
            // Frame 1: +Z by 90 degrees turns +Y into -X: the arm at (-0.5, 1, 0), its end at (-0.75, 1, 0).
            Check(Math.Abs(p[9 + 3] + 0.5) < 1e-9 && Math.Abs(p[9 + 4] - 1) < 1e-9, "frame 1 arm at " + p[12] + ", " + p[13]);
            Check(Math.Abs(p[9 + 6] + 0.75) < 1e-9, "frame 1 end x " + p[15]);
        }

        // ---- Creation errors carry meo's message naming the argument.
        MeoException e = Throws(() => Motion.Create(names, parents, offsets, clip.Fps, fc, new double[7], roots), "short rotations");
        if (e != null)
        {
            Check(e.Status == Status.InvalidArgument, "short rotations status " + e.Status);
            Check(e.StatusName == "MEO_ERROR_INVALID_ARGUMENT", "status name " + e.StatusName);
            Check(e.Message.Contains("rotations"), "short rotations message: " + e.Message);
        }
        e = Throws(() => Motion.Create(new[] { "a", "b" }, new[] { -1, 0 }, new double[6], 30, 1,
                                       new double[] { 0, 0, 0, 1, 0, 0, 0, 2 }, new double[3]), "non-unit quaternion");
        if (e != null) Check(e.Message.Length > 0 && e.Message == e.Message.Trim(), "non-unit quaternion message: " + e.Message);
        e = Throws(() => Motion.Load(Path.Combine(mocap, "no-such-file.bvh")), "missing file");
        if (e != null) Check(e.Status == Status.Io && e.Message.Contains("no-such-file.bvh"), "missing file: " + e.Status + " " + e.Message);

        // ---- Load options version 2: the animation and rate of a glTF, GLB bytes from memory.
        string glbDir = Path.Combine(Path.GetTempPath(), "meo_csharp_glb_" + System.Diagnostics.Process.GetCurrentProcess().Id);
        Directory.CreateDirectory(glbDir);
        string glbPath = Path.Combine(glbDir, "clip.glb");
        clip.Save(glbPath);
        using (Motion first = Motion.Load(glbPath, animation: "0"))
        using (Motion fast = Motion.Load(glbPath, sampleFps: 2 * clip.Fps))
        using (Motion fromBytes = Motion.FromBytes(File.ReadAllBytes(glbPath), "clip.glb", animation: "0"))
        {
            Check(first.FrameCount == clip.FrameCount, "glb animation 0 frames " + first.FrameCount);
            Check(fast.FrameCount == 2 * clip.FrameCount - 1 && fast.Fps == 2 * clip.Fps,
                  "glb sampleFps frames " + fast.FrameCount + " at " + fast.Fps);
            double[] a = first.JointPositions(), b = fromBytes.JointPositions();
            Check(a.Length == b.Length && MaxDiff(a, b, 0, a.Length) < 1e-9, "GLB bytes load as the file does");
        }
        e = Throws(() => Motion.Load(glbPath, animation: "walk"), "missing animation");
        if (e != null)
            Check(e.Status == Status.InvalidArgument && e.Message.Contains("no animation 'walk'") && e.Message.Contains("0 '"),
                  "missing animation: " + e.Message);
        e = Throws(() => Motion.Load(clipPath, animation: "1"), "animation for a BVH");
        if (e != null)
            Check(e.Status == Status.InvalidArgument && e.Message.Contains("options.animation"), "animation for a BVH: " + e.Message);
        e = Throws(() => Motion.FromBytes(new byte[] { (byte)'g', (byte)'l', (byte)'T', (byte)'F', 2, 0 }, "cut.glb"), "truncated GLB");
        if (e != null) Check(e.Message.Contains("cut.glb"), "truncated GLB: " + e.Message);
        Directory.Delete(glbDir, true);

        // ---- A session: a plain-language edit with the rule translator, then a program.
        Translator rules = Translator.Rules();
        var options = new SessionOptions { Infiller = "spline" };
        using (var session = new Session(clip, options))
        {
            Check(session.MotionCount == 1, "a new session holds motion_0 only");
            int kick = session.Edit("kick higher", "a person walks", rules);
            Check(kick == 1 && session.MotionCount == 2, "edit index " + kick);
            string program = session.Program(kick);
            Check(program.Contains("do_translate(\"left_foot\", \"up\""), "kick program: " + program);
            string report = session.ReportJson(kick);
            Check(report.Contains("\"meo-edit-report\""), "report format");
            // The edit windows from the report: every frame outside them is unchanged.
            var inWindow = new bool[fc];
            Match windows = Regex.Match(report, "\"windows\"\\s*:\\s*\\[(.*?)\\]", RegexOptions.Singleline);
            Check(windows.Success, "report has windows");
            int windowCount = 0;
            foreach (Match w in Regex.Matches(windows.Groups[1].Value, "\\{[^}]*\\}"))
            {
                int first = int.Parse(Regex.Match(w.Value, "\"first\"\\s*:\\s*(\\d+)").Groups[1].Value);
                int last = int.Parse(Regex.Match(w.Value, "\"last\"\\s*:\\s*(\\d+)").Groups[1].Value);
                for (int f = first; f <= last && f < fc; ++f) inWindow[f] = true;
                ++windowCount;
            }
            Check(windowCount >= 1, "no edit window");
            int peak = session.Query(0, "left_foot", "highest");
            Check(inWindow[peak], "the left foot's highest frame " + peak + " is inside the edit window");
            using (Motion edited = session.Motion(kick))
            {
                Check(edited.FrameCount == fc && edited.JointCount == jc, "edited motion on the source rig");
                double[] q = edited.JointPositions();
                int outside = 0;
                double outsideDiff = 0;
                for (int f = 0; f < fc; ++f)
                {
                    if (inWindow[f]) continue;
                    ++outside;
                    outsideDiff = Math.Max(outsideDiff, MaxDiff(q, positions, f * jc * 3, (f + 1) * jc * 3));
                }
                Check(outside > 50, "frames outside the window: " + outside);
                Check(outsideDiff < 1e-6, "frames outside the edit window moved by " + outsideDiff + " m");
                int y = (peak * jc + leftFoot) * 3 + 1;
                double raised = q[y] - positions[y];
                Check(raised > 0.1, "the left foot rose by " + raised + " m at frame " + peak);
                Console.WriteLine("kick higher: left foot +" + raised.ToString("F3") + " m at frame " + peak + "; " + outside +
                                  " frames outside the window moved at most " + outsideDiff.ToString("E1") + " m");
            }
            e = Throws(() => session.Edit("do a backflip"), "an instruction not understood");
            if (e != null)
            {
                Check(e.Status == Status.InvalidArgument, "backflip status " + e.Status);
                Check(e.Message.Contains("did not understand \"do a backflip\""), "backflip message: " + e.Message);
            }

            const string raise =
                "def edit():\n" +
                "    load_motion(\"motion_1\")\n" +
                "    do_translate(\"right_foot\", \"up\", when_joint(\"right_foot\", \"highest\"), amount=\"a_lot\")\n" +
                "    save_motion(\"motion_2\")\n";
            int ran = session.Run(raise, "raise the right foot");
            Check(ran == 2 && session.MotionCount == 3, "program index " + ran);
            Check(session.Program(ran).Contains("\"right_foot\""), "program text: " + session.Program(ran));
            using (Motion before = session.Motion(1))
            using (Motion after = session.Motion(2))
            {
                Check(MaxDiff(after.JointPositions(), before.JointPositions(), 0, fc * jc * 3) > 0.05, "the program changed nothing");
            }
            // A bad program: MeoException with meo's message (the line), the session unchanged.
            e = Throws(() => session.Run("def edit():\n    load_motion(\"motion_0\")\n    do_fly(\"left_foot\")\n    save_motion(\"motion_3\")\n"),
                       "a bad program");
            if (e != null)
            {
                Check(e.Status == Status.Parse || e.Status == Status.InvalidArgument, "bad program status " + e.Status);
                Check(e.Message.Contains("do_fly") && e.Message.Contains("line 3"), "bad program message: " + e.Message);
            }
            Check(session.MotionCount == 3, "a failed run changed the session");
            e = Throws(() => session.Motion(7), "motion 7");
            if (e != null) Check(e.Status == Status.OutOfRange || e.Status == Status.InvalidArgument, "motion 7 status " + e.Status);
            Check(Session.NormalizeProgram(raise, true).Contains("\"meo-program\""), "program as JSON");
            int[] contacts = session.Contacts(0, "right_foot");
            Check(contacts.Length >= 2 && contacts.Length % 2 == 0 && contacts[0] <= contacts[1], "contacts");
            double[] times = session.SourceTimes(0);
            Check(times.Length == clip.FrameCount && times[0] == 0 && Math.Abs(times[1] - 1.0 / clip.Fps) < 1e-12,
                  "source times of motion 0");
        }

        // ---- The learned infill, asked for by name with a loaded model, runs (with a log callback
        // installed: it must not disturb the call); asked for with a folder that does not exist, it is
        // refused naming it ("auto" is the spline, docs/BENCHMARKS.md "In-betweening").
        Library.SetLogCallback((level, message) => { });
        using (var model = Model.Load())
        using (var learned = new Session(clip, new SessionOptions { Infiller = "diffusion", Model = model }))
        {
            learned.Edit("kick higher");
            Check(learned.ReportJson(1).Contains("\"infiller\": \"diffusion\""), "the learned infill ran");
        }
        Library.SetLogCallback(null);
        try
        {
            using (var missing = new Session(clip, new SessionOptions { Infiller = "diffusion", ModelDir = "/nonexistent/meo-models" }))
                missing.Edit("kick higher");
            Check(false, "a missing model folder was not refused");
        }
        catch (MeoException refused)
        {
            Check(refused.Message.Contains("/nonexistent/meo-models"), "the refusal names the folder: " + refused.Message);
        }

        // ---- Handles: Dispose frees once, later use is ObjectDisposedException, not a crash.
        rules.Dispose();
        rules.Dispose();
        Check(rules.IsDisposed, "translator disposed");
        // A session keeps its own reference to its translator: disposing ours leaves it working.
        Translator own = Translator.Rules();
        using (var s3 = new Session(clip, new SessionOptions { Infiller = "spline", Translator = own }))
        {
            own.Dispose();
            Check(own.IsDisposed, "own translator disposed");
            Check(s3.Edit("kick higher") == 1, "the session's translator outlived our handle");
            ThrowsDisposed(() => s3.Edit("kick higher", null, own), "an edit with a disposed translator");
        }
        Motion taken;
        Session s2 = new Session(clip, options);
        taken = s2.Motion(0);
        s2.Dispose();
        Check(s2.IsDisposed, "session disposed");
        Check(taken.FrameCount == fc, "a motion taken from a session outlives it");
        ThrowsDisposed(() => { int n = s2.MotionCount; }, "a disposed session");
        taken.Dispose();
        clip.Dispose();
        clip.Dispose();
        Check(clip.IsDisposed, "motion disposed");
        ThrowsDisposed(() => { int n = clip.FrameCount; }, "a disposed motion");
        ThrowsDisposed(() => new Session(clip), "a session on a disposed motion");
        // Many forgotten handles are released by their finalisers.
        for (int i = 0; i < 200; ++i) Motion.FromBvh(File.ReadAllText(clipPath), "clip");
        GC.Collect();
        GC.WaitForPendingFinalizers();

        if (failures > 0)
        {
            Console.WriteLine("csharp binding test: " + failures + " failures");
            return 1;
        }
        Console.WriteLine("csharp binding test: ok");
        return 0;
    }
}
