# graspd replicas. Clients spread calls over them with client-side round robin
# through the headless Service (service-headless.yaml):
#   graspctl --server dns:///graspd-headless.graspd.svc.cluster.local:50051 ...
# Probes run graspd-health-probe on grpc.health.v1.Health over TLS (Kubernetes'
# native gRPC probes cannot speak TLS); graspd answers SERVING once started and
# NOT_SERVING while it drains on SIGTERM. TLS and tokens come from the Secrets
# graspd-tls (tls.crt, tls.key, ca.crt) and graspd-tokens (tokens.yaml), made as
# docs/security.md "Kubernetes" shows; netpol.yaml limits who may connect.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: graspd
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: server
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: graspd
      app.kubernetes.io/component: server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: graspd
        app.kubernetes.io/component: server
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      # > drain_timeout_ms (20 s, configmap.yaml): in-flight plans finish before SIGKILL.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        # Secret files are root:10001 0440: readable by graspd through the group
        # only (graspd accepts group read on root-owned secret files, nothing else).
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: graspd
          image: graspd:latest
          imagePullPolicy: IfNotPresent
          # The image's entrypoint (tini) stays; these replace its CMD.
          args: ["/opt/graspd/bin/graspd", "--config", "/etc/graspd/config/graspd.yaml"]
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: metrics
              containerPort: 9464
              protocol: TCP
          startupProbe:
            exec:
              command: ["/opt/graspd/bin/graspd-health-probe", "--address", "127.0.0.1:50051",
                        "--tls-ca", "/etc/graspd/tls/ca.crt",
                        "--tls-server-name", "graspd-headless.graspd.svc.cluster.local",
                        "--timeout-ms", "3000"]
            periodSeconds: 2
            timeoutSeconds: 5
            failureThreshold: 30   # up to 60 s to load models and start
          readinessProbe:
            exec:
              command: ["/opt/graspd/bin/graspd-health-probe", "--address", "127.0.0.1:50051",
                        "--tls-ca", "/etc/graspd/tls/ca.crt",
                        "--tls-server-name", "graspd-headless.graspd.svc.cluster.local",
                        "--timeout-ms", "3000"]
            periodSeconds: 5
            timeoutSeconds: 5
            failureThreshold: 2
          livenessProbe:
            exec:
              command: ["/opt/graspd/bin/graspd-health-probe", "--address", "127.0.0.1:50051",
                        "--tls-ca", "/etc/graspd/tls/ca.crt",
                        "--tls-server-name", "graspd-headless.graspd.svc.cluster.local",
                        "--timeout-ms", "3000"]
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 4Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: config
              mountPath: /etc/graspd/config
              readOnly: true
            - name: tls
              mountPath: /etc/graspd/tls
              readOnly: true
            - name: tokens
              mountPath: /etc/graspd/auth
              readOnly: true
      volumes:
        - name: config
          configMap:
            name: graspd-config
        - name: tls
          secret:
            secretName: graspd-tls
            defaultMode: 0440
        - name: tokens
          secret:
            secretName: graspd-tokens
            defaultMode: 0440
