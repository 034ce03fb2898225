// A motion: an immutable clip (skeleton + per-frame local rotations and root translations), from a
// BVH file, BVH text or arrays (include/meo/meo_motion.h). Arrays follow the C ABI's conventions:
// quaternions (x, y, z, w), frame-major, lengths read back in metres, Y up.
using System;
using System.Text;

namespace Meo
{
    public sealed class Motion : IDisposable
    {
        private readonly MotionHandle handle_;

        internal Motion(MotionHandle handle) { handle_ = handle; }

        /// <summary>The owning handle (for code that calls the C ABI directly).</summary>
        public MotionHandle Handle { get { return Live(); } }

        internal MotionHandle Live()
        {
            if (handle_.IsClosed || handle_.IsInvalid) throw new ObjectDisposedException("Meo.Motion");
            return handle_;
        }

        /// <summary>Frees the native motion now (safe to call twice).</summary>
        public void Dispose() { handle_.Dispose(); }

        public bool IsDisposed { get { return handle_.IsClosed; } }

        private static Native.MotionLoadOptions LoadOptions(NativeScope scope, double fpsOverride, double unitScale,
                                                            string animation, string skin, double sampleFps)
        {
            var o = new Native.MotionLoadOptions();
            Native.Check(Native.meo_motion_load_options_init(ref o, Native.MotionLoadOptionsVersion));
            o.fps_override = fpsOverride;
            o.unit_scale = unitScale;
            o.animation = scope.String(animation);
            o.skin = scope.String(skin);
            o.sample_fps = sampleFps;
            return o;
        }

        /// <summary>Loads a motion file; the format follows the extension (.bvh, .gltf, .glb, .fbx).
        /// fpsOverride: BVH: the frame rate to use instead of the header's (0: the header's);
        /// unitScale: metres per file unit (0: BVH detected, FBX the file's; glTF is metres);
        /// animation: glTF/FBX: which animation, by name or zero-based index ("1"; null: the first);
        /// skin: glTF: which skin, likewise; sampleFps: glTF/FBX: the rate keys are resampled to (0:
        /// detected). An option given for a format it does not apply to (an animation for a BVH) is
        /// a MeoException (InvalidArgument), as is an animation or skin the file lacks (the message
        /// lists the file's).</summary>
        public static Motion Load(string path, double fpsOverride = 0, double unitScale = 0, string animation = null,
                                  string skin = null, double sampleFps = 0)
        {
            if (path == null) throw new ArgumentNullException("path");
            Library.EnsureCompatible();
            using (var scope = new NativeScope())
            {
                var o = LoadOptions(scope, fpsOverride, unitScale, animation, skin, sampleFps);
                MotionHandle h;
                Native.Check(Native.meo_motion_load(out h, Native.Utf8(path), ref o));
                return new Motion(h);
            }
        }

        /// <summary>Loads BVH text; `name` stands for the file name in error messages.</summary>
        public static Motion FromBvh(string bvhText, string name = null, double fpsOverride = 0, double unitScale = 0)
        {
            if (bvhText == null) throw new ArgumentNullException("bvhText");
            return FromBytes(Encoding.UTF8.GetBytes(bvhText), name, fpsOverride, unitScale);
        }

        /// <summary>A motion from a file's bytes in memory (an engine's asset buffer): GLB when they
        /// start with the magic "glTF", glTF JSON when `name` ends in ".gltf" (buffers embedded as
        /// data: URIs), otherwise BVH text. `name` stands for the file name in error messages; the
        /// options are Load's.</summary>
        public static Motion FromBytes(byte[] data, string name = null, double fpsOverride = 0, double unitScale = 0,
                                       string animation = null, string skin = null, double sampleFps = 0)
        {
            if (data == null) throw new ArgumentNullException("data");
            Library.EnsureCompatible();
            using (var scope = new NativeScope())
            {
                var o = LoadOptions(scope, fpsOverride, unitScale, animation, skin, sampleFps);
                MotionHandle h;
                Native.Check(Native.meo_motion_load_memory(out h, data, Native.Len(data), Native.Utf8(name), ref o));
                return new Motion(h);
            }
        }

        /// <summary>Creates a motion from arrays (meo copies them).
        /// names, parents (parents[0] = -1, parents[j] &lt; j), restOffsets [j*3+axis] in units of
        /// unitScale metres; localRotations [(f*joints+j)*4+c] as (x, y, z, w); rootTranslations
        /// [f*3+axis]; restRotations (optional) [j*4+c] for rigs whose bind pose has rotated joints.
        /// Errors (MeoException, InvalidArgument) name the argument and, for values, the frame/joint.</summary>
        public static Motion Create(string[] names, int[] parents, double[] restOffsets, double fps, int frameCount,
                                    double[] localRotations, double[] rootTranslations, double[] restRotations = null,
                                    double unitScale = 1.0)
        {
            if (names == null) throw new ArgumentNullException("names");
            if (parents == null) throw new ArgumentNullException("parents");
            if (restOffsets == null) throw new ArgumentNullException("restOffsets");
            if (parents.Length != names.Length)
                throw new ArgumentException("parents has " + parents.Length + " entries for " + names.Length + " names", "parents");
            if (restOffsets.Length != names.Length * 3)
                throw new ArgumentException("restOffsets has " + restOffsets.Length + " values; " + names.Length +
                                            " joints need " + names.Length * 3, "restOffsets");
            if (restRotations != null && restRotations.Length != names.Length * 4)
                throw new ArgumentException("restRotations has " + restRotations.Length + " values; " + names.Length +
                                            " joints need " + names.Length * 4, "restRotations");
            Library.EnsureCompatible();
            using (var scope = new NativeScope())
            {
                var d = new Native.SkeletonDesc();
                d.version = Native.SkeletonDescVersion;
                d.joint_count = names.Length;
                d.names = scope.StringArray(names);
                d.parents = scope.Pin(parents);
                d.rest_offsets = scope.Pin(restOffsets);
                d.rest_rotations = scope.Pin(restRotations);
                d.unit_scale = unitScale;
                MotionHandle h;
                // Length checks of the frame arrays are meo's (its message names the argument).
                Native.Check(Native.meo_motion_create(out h, ref d, fps, frameCount, localRotations, Native.Len(localRotations),
                                                      rootTranslations, Native.Len(rootTranslations)));
                return new Motion(h);
            }
        }

        /// <summary>Writes BVH (to a temporary name, then renamed: an existing file is never left
        /// half-written).</summary>
        public void Save(string path) { Native.Check(Native.meo_motion_save(Live(), Native.Utf8(path))); }

        /// <summary>The motion as BVH text, in its source units (load it back with
        /// unitScale: UnitScale to get the same motion).</summary>
        public string ToBvh()
        {
            IntPtr text;
            UIntPtr size;
            Native.Check(Native.meo_motion_save_memory(out text, out size, Live()));
            return Native.TakeString(text);
        }

        public int FrameCount { get { return Native.meo_motion_frame_count(Live()); } }
        public int JointCount { get { return Native.meo_motion_joint_count(Live()); } }
        public double Fps { get { return Native.meo_motion_fps(Live()); } }

        /// <summary>Metres per unit of the source (file or arrays).</summary>
        public double UnitScale { get { return Native.meo_motion_unit_scale(Live()); } }

        /// <summary>The rig a retargeted motion was mapped from ("daz", ...); "" otherwise.</summary>
        public string RigName { get { return Native.FromUtf8(Native.meo_motion_rig_name(Live())); } }

        public string[] JointNames
        {
            get
            {
                MotionHandle h = Live();
                var names = new string[Native.meo_motion_joint_count(h)];
                for (int j = 0; j < names.Length; ++j) names[j] = Native.FromUtf8(Native.meo_motion_joint_name(h, j));
                return names;
            }
        }

        public int[] Parents
        {
            get
            {
                var out_ = new int[JointCount];
                Native.Check(Native.meo_motion_parents(out_, Native.Len(out_), Live()));
                return out_;
            }
        }

        /// <summary>Rest offsets in metres, [j*3+axis].</summary>
        public double[] RestOffsets()
        {
            var out_ = new double[JointCount * 3];
            Native.Check(Native.meo_motion_rest_offsets(out_, Native.Len(out_), Live()));
            return out_;
        }

        private int Count(int firstFrame, int frameCount)
        {
            return frameCount < 0 ? Math.Max(0, FrameCount - firstFrame) : frameCount;
        }

        /// <summary>Local rotations (x, y, z, w) of frames [firstFrame, firstFrame + frameCount)
        /// (frameCount -1: to the end), [(f*joints+j)*4+c]. With the restRotations given to Create,
        /// the host's own rotations.</summary>
        public double[] LocalRotations(int firstFrame = 0, int frameCount = -1, double[] restRotations = null)
        {
            int n = Count(firstFrame, frameCount);
            var out_ = new double[(long)n * JointCount * 4];
            Native.Check(Native.meo_motion_local_rotations(out_, Native.Len(out_), Live(), firstFrame, n, restRotations));
            return out_;
        }

        /// <summary>Root translations in metres, [f*3+axis].</summary>
        public double[] RootTranslations(int firstFrame = 0, int frameCount = -1)
        {
            int n = Count(firstFrame, frameCount);
            var out_ = new double[(long)n * 3];
            Native.Check(Native.meo_motion_root_translations(out_, Native.Len(out_), Live(), firstFrame, n));
            return out_;
        }

        /// <summary>World positions in metres, [(f*joints+j)*3+axis].</summary>
        public double[] JointPositions(int firstFrame = 0, int frameCount = -1)
        {
            int n = Count(firstFrame, frameCount);
            var out_ = new double[(long)n * JointCount * 3];
            Native.Check(Native.meo_motion_joint_positions(out_, Native.Len(out_), Live(), firstFrame, n));
            return out_;
        }

        /// <summary>Maps the motion onto the canonical 22-joint body. rig: a built-in rig name (cc,
        /// daz, cmu31, bandai, mixamo, smpl) or null to detect; rigMapPath: a JSON rig map.</summary>
        public Motion Retarget(string rig = null, string rigMapPath = null, bool ground = true)
        {
            using (var scope = new NativeScope())
            {
                var o = new Native.RetargetOptions();
                Native.Check(Native.meo_retarget_options_init(ref o, Native.RetargetOptionsVersion));
                o.rig = scope.String(rig);
                o.rig_map_path = scope.String(rigMapPath);
                o.ground = ground ? 1 : 0;
                MotionHandle h;
                Native.Check(Native.meo_motion_retarget(out h, Live(), ref o));
                return new Motion(h);
            }
        }
    }
}
