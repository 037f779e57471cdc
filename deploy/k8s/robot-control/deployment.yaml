# Robot control: the one graspd that hosts RobotService (bridges' Attach,
# Pick, ListRobots, EmergencyStop), behind the Service graspd-robot
# (service.yaml). Planning replicas (../deployment.yaml, robot.enabled: false)
# scale separately behind the headless Service. Apply with
#   kubectl apply -f deploy/k8s/robot-control/
# after deploy/k8s/ (namespace, TLS and token Secrets). The TLS certificate in
# the Secret graspd-tls must also name graspd-robot.graspd.svc.cluster.local.
# docs/operations.md "Robot control topology".
apiVersion: apps/v1
kind: Deployment
metadata:
  name: graspd-robot
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: robot-control
spec:
  # Exactly one, never scaled (no HPA): the robot registry is this process's.
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: graspd
      app.kubernetes.io/component: robot-control
  # Recreate: a rollout stops the old pod before the new one starts, so two
  # robot-control pods never run at once (a bridge on the old one and a Pick
  # on the new one would be NOT_FOUND). Bridges hold their arms while graspd is
  # away and re-attach on their own (reconnect_backoff_ms).
  strategy:
    type: Recreate
  template:
    metadata:
      labels:
        app.kubernetes.io/name: graspd
        app.kubernetes.io/component: robot-control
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
                        "--tls-server-name", "graspd-robot.graspd.svc.cluster.local",
                        "--timeout-ms", "3000"]
            periodSeconds: 2
            timeoutSeconds: 5
            failureThreshold: 30   # up to 60 s to load models and start
          readinessProbe:
            exec:
              command: ["/opt/graspd/bin/graspd-health-probe", "--address", "127.0.0.1:50051",
                        "--tls-ca", "/etc/graspd/tls/ca.crt",
                        "--tls-server-name", "graspd-robot.graspd.svc.cluster.local",
                        "--timeout-ms", "3000"]
            periodSeconds: 5
            timeoutSeconds: 5
            failureThreshold: 2
          livenessProbe:
            exec:
              command: ["/opt/graspd/bin/graspd-health-probe", "--address", "127.0.0.1:50051",
                        "--tls-ca", "/etc/graspd/tls/ca.crt",
                        "--tls-server-name", "graspd-robot.graspd.svc.cluster.local",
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
            name: graspd-robot-config
        - name: tls
          secret:
            secretName: graspd-tls
            defaultMode: 0440
        - name: tokens
          secret:
            secretName: graspd-tokens
            defaultMode: 0440
