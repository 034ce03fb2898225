// An editing session (include/meo/meo_session.h): motion_0 is the source; every run or edit saves
// the next motion, so undo and corrections are edits too. A failed call leaves it unchanged.
// Not thread-safe: use a session from one thread at a time.
using System;

namespace Meo
{
    /// <summary>meo_session_options. null strings take meo's defaults.</summary>
    public sealed class SessionOptions
    {
        public string Rig;               // built-in rig name, null: detect
        public string RigMapPath;        // a JSON rig map
        public double WindowSeconds = 0.75;
        public bool FootCleanup = true;
        public bool PreserveExtrema = true;
        public string Infiller;          // "auto" (null), "diffusion" or "spline"
        public string ModelDir;          // null: $MEO_MODEL_DIR, installed, source tree
        public int DiffusionSteps;       // 0: the default
        public Model Model;              // a loaded model instead of ModelDir
        public Translator Translator;    // the default translator of Edit; null: the rules
    }

    public sealed class Session : IDisposable
    {
        private readonly SessionHandle handle_;

        /// <summary>Starts a session on `source` (on the user's own rig, or canonical).</summary>
        public Session(Motion source, SessionOptions options = null)
        {
            if (source == null) throw new ArgumentNullException("source");
            Library.EnsureCompatible();
            options = options ?? new SessionOptions();
            using (var scope = new NativeScope())
            {
                var o = new Native.SessionOptions();
                Native.Check(Native.meo_session_options_init(ref o, Native.SessionOptionsVersion));
                o.rig = scope.String(options.Rig);
                o.rig_map_path = scope.String(options.RigMapPath);
                o.window_seconds = options.WindowSeconds;
                o.foot_cleanup = options.FootCleanup ? 1 : 0;
                o.preserve_extrema = options.PreserveExtrema ? 1 : 0;
                o.infiller = scope.String(options.Infiller);
                o.model_dir = scope.String(options.ModelDir);
                o.diffusion_steps = options.DiffusionSteps;
                bool modelRef = false, translatorRef = false;
                try
                {
                    // The session takes its own references; ours are held only for the call.
                    if (options.Model != null)
                    {
                        options.Model.Live().DangerousAddRef(ref modelRef);
                        o.model = options.Model.Handle.DangerousGetHandle();
                    }
                    if (options.Translator != null)
                    {
                        options.Translator.Live().DangerousAddRef(ref translatorRef);
                        o.translator = options.Translator.Handle.DangerousGetHandle();
                    }
                    SessionHandle h;
                    Native.Check(Native.meo_session_create(out h, source.Live(), ref o));
                    handle_ = h;
                }
                finally
                {
                    if (modelRef) options.Model.Handle.DangerousRelease();
                    if (translatorRef) options.Translator.Handle.DangerousRelease();
                }
            }
        }

        private SessionHandle Live()
        {
            if (handle_.IsClosed || handle_.IsInvalid) throw new ObjectDisposedException("Meo.Session");
            return handle_;
        }

        /// <summary>Frees the session and every motion on its stack (Motion objects already taken
        /// from it stay valid: they are their own handles).</summary>
        public void Dispose() { handle_.Dispose(); }

        public bool IsDisposed { get { return handle_.IsClosed; } }

        /// <summary>Motions on the stack, motion_0 included.</summary>
        public int MotionCount { get { return Native.meo_session_motion_count(Live()); } }

        /// <summary>The frame "right here" / get_current_frame() refers to.</summary>
        public void SetPlayhead(int frame) { Native.Check(Native.meo_session_set_playhead(Live(), frame)); }

        /// <summary>Runs an MEO program (Python subset or JSON, docs/MEO_LANGUAGE.md); returns the
        /// new motion's index. MeoException names the line and the problem.</summary>
        public int Run(string program, string instruction = null)
        {
            if (program == null) throw new ArgumentNullException("program");
            int index;
            Native.Check(Native.meo_session_run(out index, Live(), Native.Utf8(program), Native.Utf8(instruction)));
            return index;
        }

        /// <summary>Edits from plain language ("kick higher", "no, the other leg", "undo"); `context`
        /// describes the motion. translator: null for the session's (the rules unless
        /// SessionOptions.Translator). Returns the new motion's index; an instruction not understood
        /// is MeoException InvalidArgument with one sentence saying what was not understood.</summary>
        public int Edit(string instruction, string context = null, Translator translator = null)
        {
            if (instruction == null) throw new ArgumentNullException("instruction");
            var o = new Native.EditOptions();
            Native.Check(Native.meo_edit_options_init(ref o, Native.EditOptionsVersion));
            o.translator = IntPtr.Zero;  // the session's default translator (meo_session.h)
            bool added = false;
            try
            {
                if (translator != null)
                {
                    translator.Live().DangerousAddRef(ref added);
                    o.translator_handle = translator.Handle.DangerousGetHandle();
                }
                int index;
                Native.Check(Native.meo_session_edit_text(out index, Live(), Native.Utf8(instruction), Native.Utf8(context), ref o));
                return index;
            }
            finally
            {
                if (added) translator.Handle.DangerousRelease();
            }
        }

        /// <summary>A new Motion for motion `index`: on the source rig (default) or canonical.</summary>
        public Motion Motion(int index, bool onSourceRig = true)
        {
            MotionHandle h;
            Native.Check(Native.meo_session_motion(out h, Live(), index, onSourceRig ? 1 : 0));
            return new Motion(h);
        }

        /// <summary>The program that made motion `index` (>= 1), as canonical Python.</summary>
        public string Program(int index)
        {
            IntPtr text;
            Native.Check(Native.meo_session_program(out text, Live(), index));
            return Native.TakeString(text);
        }

        /// <summary>The edit report of motion `index` (>= 1) as JSON ("meo-edit-report").</summary>
        public string ReportJson(int index)
        {
            IntPtr text;
            Native.Check(Native.meo_session_report_json(out text, Live(), index));
            return Native.TakeString(text);
        }

        /// <summary>The frame of motion `index` where `joint` reaches `moment` (highest, lowest, ...);
        /// with isVerb the next significant extremum after it.</summary>
        public int Query(int index, string joint, string moment, bool isVerb = false)
        {
            int frame;
            Native.Check(Native.meo_session_query(out frame, Live(), index, Native.Utf8(joint), Native.Utf8(moment), isVerb ? 1 : 0));
            return frame;
        }

        /// <summary>Ground-contact runs of "left_foot" or "right_foot": pairs of inclusive frames
        /// [first0, last0, first1, last1, ...].</summary>
        public int[] Contacts(int index, string foot)
        {
            var pairs = new int[64];
            int count;
            Status s = Native.meo_session_contacts(pairs, Native.Len(pairs), out count, Live(), index, Native.Utf8(foot));
            if (s == Status.OutOfRange && count * 2 > pairs.Length)
            {
                pairs = new int[count * 2];
                s = Native.meo_session_contacts(pairs, Native.Len(pairs), out count, Live(), index, Native.Utf8(foot));
            }
            Native.Check(s);
            Array.Resize(ref pairs, count * 2);
            return pairs;
        }

        /// <summary>Per frame of motion `index`, the time in motion 0 (seconds) it shows: a retimed
        /// edit maps its frames back to the source's clock, through every edit it was made from.</summary>
        public double[] SourceTimes(int index)
        {
            int count;
            Status s = Native.meo_session_source_times(null, UIntPtr.Zero, out count, Live(), index);
            if (s != Status.OutOfRange) Native.Check(s);
            var times = new double[count];
            Native.Check(Native.meo_session_source_times(times, Native.Len(times), out count, Live(), index));
            return times;
        }

        /// <summary>Parses and validates a program without running it: canonical Python or JSON.</summary>
        public static string NormalizeProgram(string program, bool asJson = false)
        {
            if (program == null) throw new ArgumentNullException("program");
            Library.EnsureCompatible();
            IntPtr text;
            Native.Check(Native.meo_program_normalize(out text, Native.Utf8(program), asJson ? 1 : 0));
            return Native.TakeString(text);
        }
    }
}
