#include "iq/sim/renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <apriltag.h>
#include <tag36h11.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace iq::sim {

CameraModel CameraModel::FromFov(int width, int height, double hfov) {
  CameraModel c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = (width / 2.0) / std::tan(hfov / 2.0);
  c.cx = width / 2.0 - 0.5;
  c.cy = height / 2.0 - 0.5;
  return c;
}

std::vector<std::uint8_t> Image::ToGray() const {
  std::vector<std::uint8_t> g(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < g.size(); ++i) {
    const int v = (299 * rgb[3 * i] + 587 * rgb[3 * i + 1] + 114 * rgb[3 * i + 2] + 500) / 1000;
    g[i] = static_cast<std::uint8_t>(v);
  }
  return g;
}

Eigen::Isometry3d Renderer::TagInBody(const std::array<double, 3>& size, Face face) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  double yaw = 0, d = size[0] / 2;
  switch (face) {
    case Face::kFront: yaw = 0; d = size[0] / 2; break;
    case Face::kBack: yaw = M_PI; d = size[0] / 2; break;
    case Face::kLeft: yaw = M_PI / 2; d = size[1] / 2; break;
    case Face::kRight: yaw = -M_PI / 2; d = size[1] / 2; break;
  }
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = t.linear() * Eigen::Vector3d(d, 0, 0);
  return t;
}

namespace {

constexpr int kCellPixels = 8;   // texels per tag cell
constexpr int kTagCells = 12;    // 8 black-square cells + white border + quiet zone, per side

}  // namespace

struct Renderer::Impl {
  OSMesaContext ctx{};
  std::vector<std::uint8_t> buffer;
  apriltag_family_t* family{};
  std::map<int, GLuint> textures;
  double tag_size{0.2};
  double floor_x{20}, floor_y{20};
  Color floor_color{{0.55, 0.55, 0.55}};

  ~Impl() {
    if (ctx) OSMesaDestroyContext(ctx);
    if (family) tag36h11_destroy(family);
  }

  GLuint TagTexture(int id) {
    const auto it = textures.find(id);
    if (it != textures.end()) return it->second;
    image_u8_t* tag = apriltag_to_image(family, id);  // 10x10: one white cell around the tag
    const int n = kTagCells * kCellPixels;
    std::vector<std::uint8_t> tex(static_cast<size_t>(n) * n, 255);
    const int pad = (kTagCells - tag->width) / 2;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const int cx = x / kCellPixels - pad, cy = y / kCellPixels - pad;
        if (cx >= 0 && cy >= 0 && cx < tag->width && cy < tag->height) {
          tex[static_cast<size_t>(y) * n + x] = tag->buf[cy * tag->stride + cx];
        }
      }
    }
    // libapriltag's Debian build does not export image_u8_destroy; the image and its buffer
    // are plain calloc allocations (image_u8_create_stride).
    free(tag->buf);
    free(tag);
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, n, n, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 tex.data());
    textures.emplace(id, name);
    return name;
  }

  static void Vertex(const Eigen::Isometry3d& t, double x, double y, double z) {
    const Eigen::Vector3d p = t * Eigen::Vector3d(x, y, z);
    glVertex3d(p.x(), p.y(), p.z());
  }
  static void Normal(const Eigen::Isometry3d& t, double x, double y, double z) {
    const Eigen::Vector3d n = t.linear() * Eigen::Vector3d(x, y, z);
    glNormal3d(n.x(), n.y(), n.z());
  }

  static void DrawBox(const Eigen::Isometry3d& t, const std::array<double, 3>& s) {
    const double a = s[0] / 2, b = s[1] / 2, c = s[2] / 2;
    glBegin(GL_QUADS);
    Normal(t, 1, 0, 0);
    Vertex(t, a, -b, -c), Vertex(t, a, b, -c), Vertex(t, a, b, c), Vertex(t, a, -b, c);
    Normal(t, -1, 0, 0);
    Vertex(t, -a, b, -c), Vertex(t, -a, -b, -c), Vertex(t, -a, -b, c), Vertex(t, -a, b, c);
    Normal(t, 0, 1, 0);
    Vertex(t, a, b, -c), Vertex(t, -a, b, -c), Vertex(t, -a, b, c), Vertex(t, a, b, c);
    Normal(t, 0, -1, 0);
    Vertex(t, -a, -b, -c), Vertex(t, a, -b, -c), Vertex(t, a, -b, c), Vertex(t, -a, -b, c);
    Normal(t, 0, 0, 1);
    Vertex(t, -a, -b, c), Vertex(t, a, -b, c), Vertex(t, a, b, c), Vertex(t, -a, b, c);
    glEnd();
  }

  static void DrawCylinder(const Eigen::Isometry3d& t, double r, double h) {
    constexpr int kSeg = 24;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= kSeg; ++i) {
      const double a = 2 * M_PI * i / kSeg, x = std::cos(a), y = std::sin(a);
      Normal(t, x, y, 0);
      Vertex(t, r * x, r * y, h / 2);
      Vertex(t, r * x, r * y, -h / 2);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    Normal(t, 0, 0, 1);
    Vertex(t, 0, 0, h / 2);
    for (int i = 0; i <= kSeg; ++i) {
      const double a = 2 * M_PI * i / kSeg;
      Vertex(t, r * std::cos(a), r * std::sin(a), h / 2);
    }
    glEnd();
  }

  /// A tag quad on the face: texture u runs along the face's "right" as seen from outside
  /// (+y of the tag frame), v from top (+z) to bottom.
  void DrawTag(const Eigen::Isometry3d& body, const std::array<double, 3>& size,
               const TagPlacement& tag) {
    const Eigen::Isometry3d t = body * TagInBody(size, tag.face);
    const double h = tag_size * kTagCells / 8.0 / 2.0;
    constexpr double kLift = 0.002;
    glBindTexture(GL_TEXTURE_2D, TagTexture(tag.id));
    glColor3d(1, 1, 1);
    glBegin(GL_QUADS);
    Normal(t, 1, 0, 0);
    glTexCoord2d(0, 0), Vertex(t, kLift, -h, h);
    glTexCoord2d(0, 1), Vertex(t, kLift, -h, -h);
    glTexCoord2d(1, 1), Vertex(t, kLift, h, -h);
    glTexCoord2d(1, 0), Vertex(t, kLift, h, h);
    glEnd();
  }
};

Renderer::Renderer(double tag_size) : impl_(std::make_unique<Impl>()) {
  impl_->tag_size = tag_size;
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
  impl_->family = tag36h11_create();
  impl_->buffer.resize(16 * 16 * 4);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

Renderer::~Renderer() = default;

void Renderer::SetFloor(double size_x, double size_y, const Color& color) {
  impl_->floor_x = size_x;
  impl_->floor_y = size_y;
  impl_->floor_color = color;
}

Image Renderer::Render(const std::vector<BodyState>& bodies, const Eigen::Isometry3d& camera_in_map,
                       const CameraModel& cam, const std::string& hidden) {
  auto& m = *impl_;
  const size_t bytes = static_cast<size_t>(cam.width) * cam.height * 4;
  if (m.buffer.size() < bytes) m.buffer.resize(bytes);
  if (!OSMesaMakeCurrent(m.ctx, m.buffer.data(), GL_UNSIGNED_BYTE, cam.width, cam.height)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glViewport(0, 0, cam.width, cam.height);
  glClearColor(0.78f, 0.82f, 0.88f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_NORMALIZE);

  // Projection from the intrinsics (pixel i covers [i - 0.5, i + 0.5] in OpenCV coordinates).
  const double n = 0.03, f = 60.0;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(n * (-0.5 - cam.cx) / cam.fx, n * (cam.width - 0.5 - cam.cx) / cam.fx,
            -n * (cam.height - 0.5 - cam.cy) / cam.fy, n * (cam.cy + 0.5) / cam.fy, n, f);
  // View: GL eye axes are x right, y up, z backwards.
  Eigen::Matrix4d gl_from_cam = Eigen::Matrix4d::Zero();
  gl_from_cam(0, 1) = -1;
  gl_from_cam(1, 2) = 1;
  gl_from_cam(2, 0) = -1;
  gl_from_cam(3, 3) = 1;
  const Eigen::Matrix4d view = gl_from_cam * camera_in_map.inverse().matrix();
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat ambient[] = {0.55f, 0.55f, 0.55f, 1.0f};
  const GLfloat diffuse[] = {0.45f, 0.45f, 0.45f, 1.0f};
  const GLfloat direction[] = {0.3f, 0.5f, 1.0f, 0.0f};
  const GLfloat none[] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

  // Floor.
  glColor3d(m.floor_color[0], m.floor_color[1], m.floor_color[2]);
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  glVertex3d(-m.floor_x / 2, -m.floor_y / 2, 0);
  glVertex3d(m.floor_x / 2, -m.floor_y / 2, 0);
  glVertex3d(m.floor_x / 2, m.floor_y / 2, 0);
  glVertex3d(-m.floor_x / 2, m.floor_y / 2, 0);
  glEnd();

  for (const auto& b : bodies) {
    if (b.name == hidden) continue;
    glColor3d(b.color[0], b.color[1], b.color[2]);
    if (b.shape == Shape::kBox) {
      Impl::DrawBox(b.pose, b.size);
    } else {
      Impl::DrawCylinder(b.pose, b.size[0] / 2, b.size[2]);
    }
  }
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  for (const auto& b : bodies) {
    if (b.name == hidden) continue;
    for (const auto& t : b.tags) m.DrawTag(b.pose, b.size, t);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_TEXTURE_2D);
  glFinish();

  Image img;
  img.width = cam.width;
  img.height = cam.height;
  img.rgb.resize(static_cast<size_t>(cam.width) * cam.height * 3);
  const size_t pixels = static_cast<size_t>(cam.width) * cam.height;
  for (size_t i = 0; i < pixels; ++i) {
    img.rgb[3 * i] = m.buffer[4 * i];
    img.rgb[3 * i + 1] = m.buffer[4 * i + 1];
    img.rgb[3 * i + 2] = m.buffer[4 * i + 2];
  }
  return img;
}

}  // namespace iq::sim
