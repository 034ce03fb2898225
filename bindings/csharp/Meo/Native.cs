// Layer 1 of the C# binding: a 1:1 P/Invoke mirror of include/meo/meo*.h (docs/C_API.md), and the
// UTF-8 string plumbing. No behaviour beyond the calls; Motion, Session, Translator and Model are
// the layer applications use (docs/HOSTS.md, "The C# binding").
//
// The library is found by the name "meo": libmeo.so on Linux (LD_LIBRARY_PATH, a <dllmap> in
// Meo.dll.config, or the engine's plugin folder), meo.dll on Windows, libmeo.dylib on macOS.
using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using System.Text;

namespace Meo
{
    /// <summary>meo_status: the values are pinned by the C ABI and never change.</summary>
    public enum Status
    {
        Ok = 0,
        InvalidArgument = -1,
        Io = -2,
        Parse = -3,
        Unsupported = -4,
        OutOfRange = -5,
        Rig = -6,
        Cancelled = -7,
        Question = -8,  // the model asks the user a question (the exception's message); nothing changed
        Internal = -100,
    }

    internal static class Native
    {
        internal const string Lib = "meo";

        internal const uint MotionLoadOptionsVersion = 2;
        internal const uint SkeletonDescVersion = 1;
        internal const uint RetargetOptionsVersion = 1;
        internal const uint TranslatorOptionsVersion = 1;
        internal const uint SessionOptionsVersion = 3;
        internal const uint EditOptionsVersion = 2;

        [StructLayout(LayoutKind.Sequential)]
        internal struct MotionLoadOptions
        {
            public uint version;
            public double fps_override;
            public double unit_scale;
            // Version 2 (include/meo/meo_motion.h): UTF-8 strings owned by a NativeScope, or NULL.
            public IntPtr animation;
            public IntPtr skin;
            public double sample_fps;
        }

        [StructLayout(LayoutKind.Sequential)]
        internal struct SkeletonDesc
        {
            public uint version;
            public int joint_count;
            public IntPtr names;          // const char* const*
            public IntPtr parents;        // const int32_t*
            public IntPtr rest_offsets;   // const double*
            public IntPtr rest_rotations; // const double* (may be NULL)
            public double unit_scale;
        }

        [StructLayout(LayoutKind.Sequential)]
        internal struct RetargetOptions
        {
            public uint version;
            public IntPtr rig;
            public IntPtr rig_map_path;
            public int ground;
        }

        [StructLayout(LayoutKind.Sequential)]
        internal struct TranslatorOptions
        {
            public uint version;
            public IntPtr kind;
            public IntPtr llm_base_url;
            public IntPtr llm_model;
            public IntPtr llm_api_key;
            public double llm_temperature;
            public double llm_timeout_seconds;
            public double llm_deadline_seconds;
        }

        [StructLayout(LayoutKind.Sequential)]
        internal struct SessionOptions
        {
            public uint version;
            public IntPtr rig;
            public IntPtr rig_map_path;
            public double window_seconds;
            public int foot_cleanup;
            public int preserve_extrema;
            public IntPtr infiller;
            public IntPtr model_dir;
            public int diffusion_steps;
            public IntPtr model;      // const meo_model*
            public IntPtr translator; // const meo_translator*
        }

        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        internal delegate int CancelFn(IntPtr userData);

        [StructLayout(LayoutKind.Sequential)]
        internal struct EditOptions
        {
            public uint version;
            public IntPtr translator;
            public IntPtr llm_base_url;
            public IntPtr llm_model;
            public IntPtr llm_api_key;
            public double llm_temperature;
            public double llm_timeout_seconds;
            public double llm_deadline_seconds;
            public IntPtr cancel;           // meo_cancel_fn
            public IntPtr cancel_user_data;
            public IntPtr translator_handle; // const meo_translator*
        }

        // ---- meo_common.h
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern IntPtr meo_version();
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern int meo_version_number();
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern IntPtr meo_last_error_message();
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern IntPtr meo_status_name(Status status);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern void meo_string_free(IntPtr s);

        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        internal delegate void LogFn(int level, IntPtr message, IntPtr userData);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern void meo_set_log_callback(LogFn callback, IntPtr userData);

        // ---- meo_motion.h
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_load_options_init(ref MotionLoadOptions opts, uint version);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_load(out MotionHandle motion, byte[] path, ref MotionLoadOptions opts);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_load_memory(out MotionHandle motion, byte[] data, UIntPtr size, byte[] name,
                                                             ref MotionLoadOptions opts);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_save(MotionHandle motion, byte[] path);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_save_memory(out IntPtr text, out UIntPtr size, MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern void meo_motion_free(IntPtr motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern int meo_motion_frame_count(MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern double meo_motion_fps(MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern int meo_motion_joint_count(MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern IntPtr meo_motion_joint_name(MotionHandle motion, int index);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern double meo_motion_unit_scale(MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern IntPtr meo_motion_rig_name(MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_joint_positions(double[] output, UIntPtr outLen, MotionHandle motion, int firstFrame,
                                                                 int frameCount);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_create(out MotionHandle motion, ref SkeletonDesc skeleton, double fps, int frameCount,
                                                        double[] localRotations, UIntPtr rotationsLen, double[] rootTranslations,
                                                        UIntPtr translationsLen);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_parents(int[] output, UIntPtr outLen, MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_rest_offsets(double[] output, UIntPtr outLen, MotionHandle motion);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_local_rotations(double[] output, UIntPtr outLen, MotionHandle motion, int firstFrame,
                                                                 int frameCount, double[] restRotations);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_root_translations(double[] output, UIntPtr outLen, MotionHandle motion, int firstFrame,
                                                                   int frameCount);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_retarget_options_init(ref RetargetOptions opts, uint version);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_motion_retarget(out MotionHandle motion, MotionHandle source, ref RetargetOptions opts);

        // ---- meo_model.h
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_model_load(out ModelHandle model, byte[] dir);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern void meo_model_free(IntPtr model);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_model_info_json(out IntPtr text, ModelHandle model);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_translator_options_init(ref TranslatorOptions opts, uint version);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_translator_create(out TranslatorHandle translator, ref TranslatorOptions opts);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern void meo_translator_free(IntPtr translator);

        // ---- meo_session.h
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_options_init(ref SessionOptions opts, uint version);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_create(out SessionHandle session, MotionHandle motion, ref SessionOptions opts);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern void meo_session_free(IntPtr session);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)] internal static extern int meo_session_motion_count(SessionHandle session);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_set_playhead(SessionHandle session, int frame);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_run(out int index, SessionHandle session, byte[] program, byte[] instruction);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_edit_options_init(ref EditOptions opts, uint version);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_edit_text(out int index, SessionHandle session, byte[] instruction, byte[] context,
                                                            ref EditOptions opts);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_motion(out MotionHandle motion, SessionHandle session, int index, int onSourceRig);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_report_json(out IntPtr text, SessionHandle session, int index);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_program(out IntPtr text, SessionHandle session, int index);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_query(out int frame, SessionHandle session, int index, byte[] joint, byte[] moment,
                                                        int isVerb);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_contacts(int[] pairs, UIntPtr capacity, out int count, SessionHandle session, int index,
                                                           byte[] foot);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_session_source_times(double[] times, UIntPtr capacity, out int count,
                                                               SessionHandle session, int index);
        [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
        internal static extern Status meo_program_normalize(out IntPtr text, byte[] program, int asJson);

        // ---- UTF-8 plumbing (portable: no LPUTF8Str, which older Mono runtimes lack)

        /// <summary>A NUL-terminated UTF-8 copy of `s`, or null for null.</summary>
        internal static byte[] Utf8(string s)
        {
            if (s == null) return null;
            int n = Encoding.UTF8.GetByteCount(s);
            var bytes = new byte[n + 1];
            Encoding.UTF8.GetBytes(s, 0, s.Length, bytes, 0);
            return bytes;
        }

        /// <summary>The NUL-terminated UTF-8 string at `p` ("" for NULL); meo keeps ownership.</summary>
        internal static string FromUtf8(IntPtr p)
        {
            if (p == IntPtr.Zero) return "";
            int n = 0;
            while (Marshal.ReadByte(p, n) != 0) ++n;
            var bytes = new byte[n];
            Marshal.Copy(p, bytes, 0, n);
            return Encoding.UTF8.GetString(bytes);
        }

        /// <summary>A string meo returned for the caller to free: read, then meo_string_free.</summary>
        internal static string TakeString(IntPtr p)
        {
            try { return FromUtf8(p); }
            finally { meo_string_free(p); }
        }

        internal static string LastError() { return FromUtf8(meo_last_error_message()); }

        /// <summary>Throws MeoException with meo_last_error_message() when `status` is not Ok.</summary>
        internal static void Check(Status status)
        {
            // Read on the calling thread right after the failing call (the message is thread-local).
            if (status != Status.Ok) throw new MeoException(status, LastError());
        }

        internal static UIntPtr Len(Array a) { return new UIntPtr(a == null ? 0u : (ulong)a.LongLength); }
    }

    /// <summary>Unmanaged copies of strings and pinned arrays that must outlive one native call.</summary>
    internal sealed class NativeScope : IDisposable
    {
        private readonly List<IntPtr> blocks_ = new List<IntPtr>();
        private readonly List<GCHandle> pins_ = new List<GCHandle>();

        public IntPtr String(string s)
        {
            if (s == null) return IntPtr.Zero;
            byte[] bytes = Native.Utf8(s);
            IntPtr p = Marshal.AllocHGlobal(bytes.Length);
            blocks_.Add(p);
            Marshal.Copy(bytes, 0, p, bytes.Length);
            return p;
        }

        public IntPtr Pin(Array a)
        {
            if (a == null) return IntPtr.Zero;
            GCHandle h = GCHandle.Alloc(a, GCHandleType.Pinned);
            pins_.Add(h);
            return h.AddrOfPinnedObject();
        }

        /// <summary>An array of `count` pointers to UTF-8 copies of `strings` (a const char* const*).</summary>
        public IntPtr StringArray(string[] strings)
        {
            if (strings == null) return IntPtr.Zero;
            var ptrs = new IntPtr[strings.Length];
            for (int i = 0; i < strings.Length; ++i) ptrs[i] = String(strings[i]);
            return Pin(ptrs);
        }

        public void Dispose()
        {
            foreach (GCHandle h in pins_) h.Free();
            foreach (IntPtr p in blocks_) Marshal.FreeHGlobal(p);
            pins_.Clear();
            blocks_.Clear();
        }
    }
}
